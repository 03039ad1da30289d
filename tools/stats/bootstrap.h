// pitch::stats bootstrap: seeded, stratified bootstrap confidence intervals (percentile and
// BCa) and the probability of improvement P(X > Y), after "Deep RL at the Edge of the
// Statistical Precipice" (Agarwal et al., NeurIPS 2021) and its rliable library.
//
// Every interval is a pair of quantiles of the bootstrap replicates, so it never leaves the
// range the statistic itself can take on the data (a count stays >= 0, a ratio in [0, 1]).
// The replicates are drawn with learning::Rng from `seed`: the same inputs and seed give the
// same interval on every platform.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "tools/stats/stats.h"

namespace pitch::stats {

/// How the replicates become an interval.
enum class BootstrapMethod {
  kPercentile,  ///< the level/2 and 1 - level/2 quantiles of the replicates
  kBCa,         ///< bias-corrected and accelerated (Efron 1987): quantiles moved by z0 and the
                ///< jackknife acceleration
};

/// The settings of a bootstrap.
struct BootstrapOptions {
  int resamples = 2000;  ///< replicates drawn
  double level = 0.95;   ///< coverage of the interval
  std::uint64_t seed = 1;
  BootstrapMethod method = BootstrapMethod::kPercentile;
};

/// A statistic of one (pooled) sample.
using Statistic = std::function<double(std::span<const double>)>;

/// The statistic on the data and its bootstrap interval.
struct Estimate {
  double value = 0.0;
  Interval ci;
};

/// Stratified bootstrap: each replicate draws n_i values with replacement from stratum i (a
/// task, a problem), pools them and applies `statistic`. One stratum is the ordinary bootstrap.
/// Empty strata are skipped; with no data at all, value and interval are NaN. A sample of one
/// value, or a constant one, gives a zero-width interval at the value.
Estimate bootstrap(const std::vector<std::vector<double>>& strata, const Statistic& statistic,
                   const BootstrapOptions& options = {});
/// The same for one sample.
Estimate bootstrap(std::span<const double> sample, const Statistic& statistic,
                   const BootstrapOptions& options = {});

/// A statistic of two samples, e.g. a difference of their means.
using TwoSampleStatistic = std::function<double(std::span<const double>, std::span<const double>)>;

/// The bootstrap of a two-sample statistic: x and y resampled independently (each its own
/// stratum); NaN when either is empty.
Estimate bootstrap_two_sample(std::span<const double> x, std::span<const double> y,
                              const TwoSampleStatistic& statistic,
                              const BootstrapOptions& options = {});

/// The probability of improvement P(X > Y) + P(X = Y) / 2 of a draw X of `x` over a draw Y of
/// `y` (the Mann-Whitney U of x divided by n_x n_y), in [0, 1]; NaN when either is empty.
/// `lower_is_better` counts X < Y as the improvement instead.
double probability_of_improvement(std::span<const double> x, std::span<const double> y,
                                  bool lower_is_better = false);

/// That probability with a bootstrap interval (x and y resampled independently, each its own
/// stratum), always inside [0, 1].
Estimate probability_of_improvement_ci(std::span<const double> x, std::span<const double> y,
                                       bool lower_is_better = false,
                                       const BootstrapOptions& options = {});

/// A performance profile (stats::performance_profile) with a pointwise bootstrap band: every
/// threshold's share and interval come from the same replicates (one seed), so the band is that
/// of one resampled profile, and it stays in [0, 1].
struct ProfileEstimate {
  std::vector<double> share, lower, upper;  ///< one per threshold
};
ProfileEstimate performance_profile_ci(std::span<const double> x,
                                       std::span<const double> thresholds,
                                       bool lower_is_better = false,
                                       const BootstrapOptions& options = {});

/// The q-quantile (0 <= q <= 1) of a sorted sample with linear interpolation between order
/// statistics (Hyndman-Fan type 7, numpy's default); NaN when empty.
double quantile_sorted(std::span<const double> sorted, double q);

}  // namespace pitch::stats
