extends: grid.yaml
learning: {max_table_mb: -1}
# cmd: validate {file}
# exit: 2
# where: {file}:2:\d+: learning\.max_table_mb: 
