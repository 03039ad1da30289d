// pitch::stats statistics: summaries over seeds and two-sample tests for the decision report.
// Distributions and quantiles come from Boost.Math (students_t, normal); nothing hand-rolled.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace pitch::stats {

/// A closed interval, e.g. a 95% confidence interval.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// The arithmetic mean; NaN for an empty sample.
double mean(std::span<const double> x);
/// The sample standard deviation (n - 1 in the denominator); NaN when n < 2.
double sd(std::span<const double> x);
/// The median; NaN for an empty sample.
double median(std::span<const double> x);
/// The interquartile mean: the mean of the middle half, floor(n/4) values cut from each end
/// (scipy.stats.trim_mean(x, 0.25), as rliable); NaN for an empty sample.
double iqm(std::span<const double> x);
/// The t-based confidence interval of the mean at `level` (e.g. 0.95): mean +- t * sd/sqrt(n).
/// For n < 2 both ends are the mean (NaN when empty).
Interval mean_ci(std::span<const double> x, double level = 0.95);

/// A two-sample test result.
struct TestResult {
  double statistic = 0.0;  ///< t (Welch) or U of the first sample (Mann-Whitney)
  double df = 0.0;         ///< Welch-Satterthwaite degrees of freedom; 0 for Mann-Whitney
  double z = 0.0;          ///< Mann-Whitney: the normal approximation's z; 0 for Welch
  double p_value = 1.0;    ///< two-sided
};

/// Welch's unequal-variance t-test of mean(a) - mean(b), two-sided. Needs n >= 2 in both
/// samples; p = 1 (t = 0) when both variances are 0 and the means agree, p = 0 when they differ.
TestResult welch_t_test(std::span<const double> a, std::span<const double> b);

/// The Mann-Whitney U test, two-sided, normal approximation with tie correction and a
/// continuity correction of 0.5 (as R's wilcox.test(exact = FALSE)). statistic = U of `a`
/// (the number of pairs a > b, ties counted one half). p = 1 when every value is tied.
TestResult mann_whitney_u(std::span<const double> a, std::span<const double> b);

/// Wilcoxon's signed-rank test of paired differences `d` (a - b per pair), two-sided. Zero
/// differences are dropped, tied |d| get midranks; statistic = V, the sum of the ranks of the
/// positive differences (R's V). Exact (the permutation distribution of V given the ranks, ties
/// included) for up to kExactSignedRankLimit nonzero differences, else the normal approximation
/// with tie and continuity corrections. Without ties the exact p equals R's
/// wilcox.test(paired = TRUE, exact = TRUE). p = 1 when every difference is 0.
inline constexpr std::size_t kExactSignedRankLimit = 200;
TestResult wilcoxon_signed_rank(std::span<const double> d);

/// Cohen's d: (mean(a) - mean(b)) / pooled sd; 0 when both samples are constant and equal,
/// +-inf when constant and different.
double cohens_d(std::span<const double> a, std::span<const double> b);

/// The rank-biserial correlation 2 U_a / (n_a n_b) - 1, in [-1, 1]: +1 when every a exceeds
/// every b.
double rank_biserial(std::span<const double> a, std::span<const double> b);

/// The two-sided critical value of Student's t with `df` degrees of freedom at `level`.
double t_critical(double df, double level = 0.95);

/// Holm's step-down adjustment of a family of p-values (same order as given): the i-th
/// smallest becomes max over j <= i of min(1, (m - j + 1) p_(j)). Rejecting where the adjusted
/// p < alpha keeps the family-wise error rate at alpha.
std::vector<double> holm_adjust(std::span<const double> p_values);

/// The smallest difference of means a two-sided test at `alpha` detects with `power`, for
/// `n` seeds per group and a spread `sd` (normal approximation:
/// (z_{1-alpha/2} + z_power) sd sqrt(2 / n); `paired`: sd is that of the paired differences,
/// and the factor is sqrt(1 / n)). +inf when n < 1.
double minimum_detectable_difference(double sd, double n, bool paired = false, double alpha = 0.05,
                                     double power = 0.8);
/// The seeds per group a two-sided test at `alpha` needs to detect `difference` with `power`
/// (the inverse of minimum_detectable_difference, rounded up; at least 2).
double seeds_for_difference(double difference, double sd, bool paired = false, double alpha = 0.05,
                            double power = 0.8);

/// The seeds per group a two-sided rank test (Mann-Whitney, or Gehan's at a common horizon) at
/// `alpha` needs to detect a probability of improvement `p_better` (P(A better), ties half) with
/// `power`, two equal groups: Noether's (1987) approximation, n = (z_{1-alpha/2} + z_power)^2 /
/// (6 (p - 1/2)^2), rounded up, at least 2. +inf at p = 1/2.
double seeds_for_probability(double p_better, double alpha = 0.05, double power = 0.8);

/// A performance profile: for each threshold tau, the fraction of `x` above tau (at or below
/// it when `lower_is_better`), in [0, 1].
std::vector<double> performance_profile(std::span<const double> x,
                                        std::span<const double> thresholds,
                                        bool lower_is_better = false);

/// A word for the size of an effect |d| after Cohen: negligible, small, medium, large.
const char* effect_size_word(double d);

}  // namespace pitch::stats
