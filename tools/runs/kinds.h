// pitch::runs experiment kinds: one descriptor per kind (its name, how to make its experiment,
// and every figure it reports with an explicit direction), so that training, evaluation and the
// report look a kind up here instead of switching on it or guessing from figure names.
#pragma once

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tools/runs/experiment.h"
#include "tools/runs/results.h"
#include "tools/runs/run_eval.h"
#include "worlds/world.h"

namespace pitch::runs {

/// A figure of a run (a metrics.csv column or a summary.json key) and which way is better.
struct FigureSpec {
  std::string name;
  bool lower_is_better = true;
  /// A value that means "no measurement" (ball finding's greedy_steps is -1 when the greedy
  /// path did not reach the ball); NaN: none.
  double missing = std::numeric_limits<double>::quiet_NaN();
  /// A summary.json boolean that, when false, makes the figure a failure (greedy_steps of a
  /// greedy path that loops: "greedy_success"); "": none. Read by runs::figure_reading.
  std::string failed_unless{};
  /// A "time to" figure: a run that never got there is censored (placeholder value), so it is
  /// summarised by Kaplan-Meier and compared by rank only.
  bool censored = false;
  /// Measures the machine as much as the method (wall-clock seconds and rates, anything
  /// derived from them): run information, never compared, never in a Holm family, never a
  /// check expectation.
  bool wall_clock = false;
  /// Computed by the report from other figures (not a summary.json key).
  bool derived = false;
  /// A fixed policy's figure (a random or scripted team on the same evaluation episodes), shown
  /// beside the learned one: the same for every configuration by design, so not compared.
  bool baseline = false;
  /// The report draws the figure's performance profile (the share of runs at or better than
  /// each value, Agarwal et al. 2021) with a 95% bootstrap band.
  bool profile = false;
  /// A natural threshold of the figure, marked on its profile and quoted as the share of runs
  /// better than it (goal difference 0: the team wins); NaN: none.
  double threshold = std::numeric_limits<double>::quiet_NaN();
  /// A "time to" figure counted in environment steps (decisions_to_convergence): a question
  /// about it is asked per environment step; other "time to" figures count episodes.
  bool environment_steps = false;
};

/// A fixed policy's figure drawn across a learning curve as a horizontal line (keepaway: the
/// benchmark keepers' mean episode duration on the runs' evaluation kick-offs).
struct CurveReference {
  std::string column;  ///< the curve it is drawn on (a metrics.csv column)
  std::string figure;  ///< the summary.json figure, averaged over the experiment's runs
  std::string label;   ///< its legend text
};

/// One experiment kind.
struct KindSpec {
  worlds::ExperimentKind kind = worlds::ExperimentKind::kNone;
  std::string name;  ///< experiment.kind in world files (worlds::kind_name, the one spelling)
  /// Makes the kind's experiment; null for a kind that cannot be trained.
  std::unique_ptr<Experiment> (*make)(const worlds::World&, const ExperimentOptions&) = nullptr;
  std::vector<FigureSpec> figures;  ///< every figure it reports (common ones included)
  /// The report's learning curves: metrics.csv columns, in order (those every run has).
  std::vector<std::string> curves;
  /// The figures the report compares, in order; the first present is the primary one.
  /// "final X" is the mean of the last 10% of episodes of column X; other names are
  /// summary.json figures, or derived: seconds_to_convergence (wall seconds up to
  /// converged_episode) and decisions_to_convergence (env_steps spent up to it).
  std::vector<std::string> compared;
  /// The report's curves are drawn as a trailing moving average over this many episodes of
  /// each run (then the mean and band over seeds); 1: every episode as it is.
  int curve_window = 1;
  /// Horizontal reference lines on the curves.
  std::vector<CurveReference> curve_references;
  /// Evaluates a finished run of the kind (`pitch eval`, tools/runs/run_eval.h); null for a
  /// kind with nothing to evaluate.
  EvaluateFn evaluate = nullptr;
  /// Its figures in a RunResult and in summary.json (none: kind none).
  KindResultType result{};
  /// Its runs record trajectories (`--trajectories`, trajectories/episode_*.csv).
  bool trajectories = false;
};

/// Every kind, in the order of worlds::ExperimentKind.
const std::vector<KindSpec>& experiment_kinds();

/// The descriptor of `kind`.
const KindSpec& kind_spec(worlds::ExperimentKind kind);

/// Whether a smaller value of figure `name` is better in runs of `kind`: the kind's own list,
/// then the figures every run has; nullopt for a figure the kind does not report (the report
/// then does not rank by it).
std::optional<bool> lower_is_better(worlds::ExperimentKind kind, const std::string& name);

/// The descriptor of figure `name` in runs of `kind`: the kind's own list, then the figures
/// every run has; null for a figure the kind does not report.
const FigureSpec* figure_spec(worlds::ExperimentKind kind, const std::string& name);

/// The "no measurement" value of figure `name` in runs of `kind` (NaN: none).
double missing_value(worlds::ExperimentKind kind, const std::string& name);

/// The experiment kind of a result (KindSpec::result).
worlds::ExperimentKind kind_of(const RunResult& result);

/// Reads a summary.json of a run of `kind`: the figures every run has, then the kind's
/// (KindSpec::result); InputError "<path>: /<key>: <why>" for a missing or mistyped key (other
/// keys are ignored), and for a kind without results.
RunResult result_from_json(const nlohmann::json& summary, const std::filesystem::path& path,
                           worlds::ExperimentKind kind);

}  // namespace pitch::runs
