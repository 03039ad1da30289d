// pitch::stats (the report's statistics) against a published Welch example and hand-computed
// values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tools/stats/stats.h"

namespace pitch::stats {
namespace {

// Wikipedia, "Welch's t-test", example 1 (unequal variances, n = 15 each):
// t = -2.46, df = 24.99 (24.9 in the table's rounding), p = 0.021.
const std::vector<double> kA1 = {27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1,
                                 21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
const std::vector<double> kA2 = {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0,
                                 24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};

TEST(Stats, MeanSdMedian) {
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(mean(x), 5.0);
  EXPECT_NEAR(sd(x), std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_DOUBLE_EQ(median(x), 4.5);
  EXPECT_TRUE(std::isnan(mean(std::vector<double>{})));
  EXPECT_TRUE(std::isnan(sd(std::vector<double>{1.0})));
}

TEST(Stats, ConfidenceIntervalUsesStudentT) {
  // n = 5, mean 3, sd sqrt(2.5); t(0.975, 4) = 2.776445.
  const std::vector<double> x = {1, 2, 3, 4, 5};
  const Interval ci = mean_ci(x);
  const double half = 2.7764451051977987 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_NEAR(ci.lo, 3.0 - half, 1e-9);
  EXPECT_NEAR(ci.hi, 3.0 + half, 1e-9);
  EXPECT_NEAR(t_critical(10), 2.228138851986, 1e-9);
  const Interval one = mean_ci(std::vector<double>{7.0});
  EXPECT_EQ(one.lo, 7.0);
  EXPECT_EQ(one.hi, 7.0);
}

TEST(Stats, WelchPublishedExample) {
  const TestResult r = welch_t_test(kA1, kA2);
  EXPECT_NEAR(r.statistic, -2.455356, 1e-5);
  EXPECT_NEAR(r.df, 24.98853, 1e-4);
  EXPECT_NEAR(r.p_value, 0.021378, 1e-5);
  const TestResult swapped = welch_t_test(kA2, kA1);
  EXPECT_NEAR(swapped.statistic, 2.455356, 1e-5);
  EXPECT_NEAR(swapped.p_value, r.p_value, 1e-12);
}

TEST(Stats, WelchDegenerateSamples) {
  const std::vector<double> same = {3, 3, 3};
  EXPECT_EQ(welch_t_test(same, same).p_value, 1.0);
  EXPECT_EQ(welch_t_test(same, std::vector<double>{4, 4, 4}).p_value, 0.0);
}

TEST(Stats, MannWhitneyWithTiesByHand) {
  // By hand: U_a = 9 of 42 pairs; ties {2 x3, 4 x2} give sum(t^3 - t) = 30;
  // var = 6*7/12 * (14 - 30/156) = 48.326923; z = (|9 - 21| - 0.5)/sqrt(var) = 1.654258;
  // p = 2 (1 - Phi(z)) = 0.098075; rank-biserial 2*9/42 - 1 = -0.571429.
  const std::vector<double> a = {1.1, 2.0, 2.0, 3.5, 5.0, 7.0};
  const std::vector<double> b = {2.0, 4.0, 4.0, 6.0, 8.0, 9.0, 10.0};
  const TestResult r = mann_whitney_u(a, b);
  EXPECT_DOUBLE_EQ(r.statistic, 9.0);
  EXPECT_NEAR(r.z, -1.654258, 1e-6);
  EXPECT_NEAR(r.p_value, 0.098075, 1e-6);
  EXPECT_NEAR(rank_biserial(a, b), -0.5714286, 1e-6);
  EXPECT_NEAR(rank_biserial(b, a), 0.5714286, 1e-6);
  const std::vector<double> tied = {5, 5, 5};
  EXPECT_EQ(mann_whitney_u(tied, tied).p_value, 1.0);
}

TEST(Stats, CohensD) {
  EXPECT_NEAR(cohens_d(kA1, kA2), -0.8965694, 1e-6);
  EXPECT_STREQ(effect_size_word(-0.8965694), "large");
  EXPECT_STREQ(effect_size_word(0.3), "small");
  EXPECT_EQ(cohens_d(std::vector<double>{1, 1}, std::vector<double>{1, 1}), 0.0);
}

}  // namespace
}  // namespace pitch::stats
