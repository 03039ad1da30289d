// pitch::stats survival: the Kaplan-Meier estimate for "time to" figures with runs that never
// get there (censored), so a run that never converged is neither dropped nor averaged in as
// episodes + 1. Conventions follow R's survival::survfit (conf.type = "log", Greenwood variance).
#pragma once

#include <span>
#include <vector>

#include "tools/stats/stats.h"

namespace pitch::stats {

/// One observation: the time (e.g. converged_episode) or, when !event, the time it was last
/// seen without the event (censored: the run ended first).
struct TimeToEvent {
  double time = 0.0;
  bool event = true;
};

/// One step of the Kaplan-Meier curve, at a time with at least one event.
struct SurvivalStep {
  double time = 0.0;
  int at_risk = 0;        ///< observations with time >= this time
  int events = 0;         ///< events at this time
  double survival = 1.0;  ///< S(t) just after this time
  Interval band;          ///< pointwise confidence band of S(t), inside [0, 1]
};

/// The Kaplan-Meier estimate.
struct KaplanMeier {
  int n = 0;       ///< observations
  int events = 0;  ///< of which reached the event
  std::vector<SurvivalStep> steps;
  /// The median time: the first time S(t) <= 0.5 (the midpoint to the next event time when S
  /// is exactly 0.5 on a stretch); +inf when S never falls to 0.5 (fewer than half the runs
  /// got there); NaN when n == 0.
  double median = 0.0;
  /// Its interval: where the band's lower and upper curves fall to 0.5 (+inf when the upper
  /// curve never does).
  Interval median_ci;
};

/// The Kaplan-Meier estimate of `data` with a pointwise band at `level` (log transform:
/// S exp(+-z se), se^2 = sum d / (n (n - d)) (Greenwood), clipped to [0, 1]).
KaplanMeier kaplan_meier(std::span<const TimeToEvent> data, double level = 0.95);

/// A two-sample test of "time to" data with censoring.
struct SurvivalTest {
  double statistic = 0.0;  ///< Gehan's W: sum over `a` of Mantel's scores (> 0: a later)
  double z = 0.0;          ///< W over its permutation standard deviation
  double p_value = 1.0;    ///< two-sided, normal approximation; 1 when there is no event
  int events = 0;          ///< events in both samples together
};

/// Gehan's generalised Wilcoxon test in Mantel's form: each observation scores the number of
/// observations definitely before it minus the number definitely after it (an event at t is
/// definitely before an event later than t and before a censored time at or after t; two
/// censored times, or a censored time before an event, are undetermined), W sums the scores of
/// `a`, and its permutation variance is n_a n_b / (N (N - 1)) sum U^2. With every censored time
/// at one common horizon beyond every event it equals the Mann-Whitney test (no continuity
/// correction) with the censored runs tied last.
SurvivalTest gehan_test(std::span<const TimeToEvent> a, std::span<const TimeToEvent> b);

}  // namespace pitch::stats
