"""pitch.tables: a run's metrics as a pandas DataFrame when the pandas package is importable,
else as the dict of column name -> float64 numpy array (pitch does not depend on pandas)."""


def metrics_table(columns):
    """`columns` (metrics.csv's columns in file order, name -> float64 array) as
    pandas.DataFrame(columns) when pandas imports, else unchanged."""
    try:
        import pandas
    except ImportError:
        return columns
    return pandas.DataFrame(columns)
