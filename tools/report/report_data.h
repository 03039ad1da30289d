// pitch report data: run and sweep directories read back and grouped into experiments and
// configurations, with the figures the decision report compares.
#pragma once

#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "tools/runs/figure_values.h"
#include "tools/runs/run_reader.h"

namespace pitch::report {

/// One training run as the report sees it.
struct ReportRun {
  std::string id;       ///< job id (sweep) or the run directory's name
  std::string config;   ///< configuration label
  std::string problem;  ///< the sweep it came from ("" for a run directory given alone)
  std::map<std::string, std::string> values;  ///< factor -> label
  runs::RunFiles files;
  runs::MetricsColumns metrics;
};

/// A figure to compare: one number per run.
struct Figure {
  std::string name;  ///< e.g. "converged_episode", "final steps"
  bool lower_is_better = true;
  bool from_summary = true;  ///< a summary.json key (else computed from metrics.csv)
  bool censored = false;     ///< a "time to" figure (runs::FigureSpec::censored)
  bool wall_clock = false;   ///< a wall-clock figure, not compared (runs::FigureSpec)
  bool baseline = false;     ///< a fixed policy's figure, shown, not compared (runs::FigureSpec)
  bool profile = false;      ///< its performance profile is drawn (runs::FigureSpec)
  double threshold = std::numeric_limits<double>::quiet_NaN();  ///< runs::FigureSpec::threshold
};

/// One configuration: its runs (one per seed).
struct ReportConfig {
  std::string label;
  std::map<std::string, std::string> values;
  std::vector<const ReportRun*> runs;
};

/// One experiment kind present in the inputs.
struct ReportExperiment {
  std::string kind;  ///< the world's experiment.kind
  /// The sweep its runs came from ("" for run directories given alone): configurations of two
  /// sweeps are two problems (another world, other rewards) and are never compared.
  std::string problem;
  /// A name for titles and file names: the kind, or the sweep's name.
  std::string id() const { return problem.empty() ? kind : problem; }
  std::vector<std::string> factors;  ///< what the configurations differ in
  std::vector<ReportConfig> configs;
  std::vector<std::string> curves;  ///< metrics.csv columns drawn as learning curves
  std::vector<Figure> figures;      ///< compared figures; figures[0] is the primary one
};

/// Reads every input: a sweep directory (index.json; its finished jobs) or a run directory
/// (summary.json). runs::InputError naming the input when it is neither or a file is malformed.
/// `warnings` receives one line per skipped (unfinished) job.
std::vector<ReportRun> load_report_runs(const std::vector<std::filesystem::path>& inputs,
                                        std::vector<std::string>& warnings);

/// Groups runs by problem (experiment kind and the sweep they came from), then configuration
/// (in first-seen order), and picks the curves and figures each experiment has.
std::vector<ReportExperiment> group_runs(const std::vector<ReportRun>& runs);

/// The reading of a figure for a run (runs::figure_reading: measured, failed, censored at the
/// run's budget, or absent).
runs::FigureReading reading_of(const ReportRun& run, const Figure& figure);

/// The value of a figure for a run as ranks order it (runs::ranked_value): a failure is the
/// worst value (+-inf), a run that never got there +inf, a run without the figure NaN.
double figure_value(const ReportRun& run, const Figure& figure);

/// Words for a value figure_value gives that is not a number ("failed", "not reached", "--");
/// "" for a number.
std::string value_words(double v, const Figure& figure);

/// True when the run is a ball-finding one whose greedy path became optimal (converged_episode).
bool converged(const ReportRun& run);

/// The last 10% of a metrics column (at least one episode), averaged.
double final_mean(const std::vector<double>& column);

}  // namespace pitch::report
