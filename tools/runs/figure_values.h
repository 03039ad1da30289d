// pitch::runs figure values: the one reading of a run's figure that every consumer uses (the
// report's summaries, comparisons, curves and profiles, `pitch eval`, `pitch check`). What "no
// measurement" means comes from the kind registry (tools/runs/kinds.h): a failure (a greedy path
// that loops or never reaches the ball) is the worst outcome, never a small number and never
// dropped; a "time to" figure of a run that never got there is censored at the run's budget on
// the figure's axis (episodes, environment steps), never a placeholder value.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "tools/runs/kinds.h"
#include "tools/runs/run_reader.h"

namespace pitch::runs {

/// What a run's value of a figure is.
enum class ValueState {
  kMeasured,  ///< a number
  kFailed,    ///< the run failed at it (worst outcome): no number to average
  kCensored,  ///< a "time to" figure that did not happen within the run's budget
  kAbsent,    ///< the run has no such figure (another kind, an older pitch, null)
};

/// One run's value of one figure.
struct FigureReading {
  ValueState state = ValueState::kAbsent;
  /// Measured: the value (a "time to" figure: when it happened); otherwise NaN.
  double value = std::numeric_limits<double>::quiet_NaN();
  /// A "time to" figure: the run's budget on the figure's axis (episodes run, environment
  /// steps spent, wall seconds), the horizon it was watched up to; NaN for other figures.
  double horizon = std::numeric_limits<double>::quiet_NaN();
  bool measured() const { return state == ValueState::kMeasured; }
};

/// The reading of figure `name` of a finished run: a summary.json key (booleans as 0/1), a
/// derived "time to" figure (decisions_to_convergence: environment steps spent up to the
/// converged episode; seconds_to_convergence: wall seconds up to it), or "final X" (the mean of
/// the last 10% of episodes of metrics.csv column X). Absent when the run lacks it.
FigureReading figure_reading(const RunFiles& run, const std::string& name);

/// The reading of one metrics.csv value of `column` (a learning curve's point): failed when it
/// is the kind's "no measurement" value (greedy_steps -1).
FigureReading column_reading(const KindSpec& kind, const std::string& column, double raw);

/// The value a rank-based summary or test orders: measured as is; failed as the worst possible
/// outcome (+inf when lower is better, -inf otherwise); censored as +inf (not yet happened);
/// absent NaN.
double ranked_value(const FigureReading& r, bool lower_is_better);

/// The median of ranked values (ranked_value: failures as +-inf, so the median is a failure
/// when half of them or more failed); NaN when empty.
double ranked_median(std::vector<double> values);

/// The mean of the last 10% of a metrics column (at least one episode); NaN when empty.
double final_mean(std::span<const double> column);

/// Words for a reading that is not a number ("greedy path failed", "not reached in 40
/// episodes"); "" for a measured one.
std::string reading_words(const FigureReading& r, const std::string& name);

}  // namespace pitch::runs
