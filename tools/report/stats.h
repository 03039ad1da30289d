// pitch::report statistics: summaries over seeds and two-sample tests for the decision report.
// Distributions and quantiles come from Boost.Math (students_t, normal); nothing hand-rolled.
#pragma once

#include <span>
#include <vector>

namespace pitch::report {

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

/// Cohen's d: (mean(a) - mean(b)) / pooled sd; 0 when both samples are constant and equal,
/// +-inf when constant and different.
double cohens_d(std::span<const double> a, std::span<const double> b);

/// The rank-biserial correlation 2 U_a / (n_a n_b) - 1, in [-1, 1]: +1 when every a exceeds
/// every b.
double rank_biserial(std::span<const double> a, std::span<const double> b);

/// The two-sided critical value of Student's t with `df` degrees of freedom at `level`.
double t_critical(double df, double level = 0.95);

/// A word for the size of an effect |d| after Cohen: negligible, small, medium, large.
const char* effect_size_word(double d);

}  // namespace pitch::report
