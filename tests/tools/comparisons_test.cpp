// Which configurations a report compares: one factor at a time, inside one problem, with a
// Holm-corrected family.
#include "tools/report/comparisons.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pitch::report {
namespace {

TEST(Comparisons, OnlyConfigurationsThatDifferInOneFactor) {
  // The best (B) and the runner-up (A) differ in algorithm AND grid: never compared. A-C is an
  // algorithm comparison at grid 402, B-C a grid comparison for optimized-sarsa.
  const std::vector<ConfigSample> configs{
      {"sarsa_402", {{"algo", "sarsa"}, {"grid", "402"}}, {10, 11, 12, 13}},
      {"optimized-sarsa_1602", {{"algo", "optimized-sarsa"}, {"grid", "1602"}}, {5, 6, 7, 8}},
      {"optimized-sarsa_402", {{"algo", "optimized-sarsa"}, {"grid", "402"}}, {20, 21, 22, 23}},
  };
  const auto cs = compare_by_factor(configs, true);
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_EQ(cs[0].factor, "algo");
  EXPECT_EQ(cs[0].label_a, "sarsa_402");
  EXPECT_EQ(cs[0].label_b, "optimized-sarsa_402");
  EXPECT_EQ(cs[0].fixed, (std::map<std::string, std::string>{{"grid", "402"}}));
  EXPECT_EQ(cs[1].factor, "grid");
  EXPECT_EQ(cs[1].label_a, "optimized-sarsa_1602");
  for (const auto& c : cs) {
    EXPECT_FALSE(c.label_a == "sarsa_402" && c.label_b == "optimized-sarsa_1602");
    EXPECT_GE(c.improvement.ci.lo, 0.0);
    EXPECT_LE(c.improvement.ci.hi, 1.0);
  }
  // Lower is better: every sarsa_402 value beats every optimized-sarsa_402 value.
  EXPECT_EQ(cs[0].improvement.value, 1.0);
  EXPECT_EQ(cs[0].iqm_difference.value, 11.5 - 21.5);
  EXPECT_LT(cs[0].iqm_difference.ci.hi, 0.0);
}

TEST(Comparisons, SingleDifference) {
  EXPECT_EQ(single_difference({{"a", "1"}, {"b", "2"}}, {{"a", "1"}, {"b", "3"}}), "b");
  EXPECT_EQ(single_difference({{"a", "1"}, {"b", "2"}}, {{"a", "2"}, {"b", "3"}}), "");
  EXPECT_EQ(single_difference({{"a", "1"}}, {{"a", "1"}}), "");
}

TEST(Comparisons, ConstantSeriesIsNotTested) {
  const std::vector<ConfigSample> configs{{"x", {{"algo", "sarsa"}}, {35, 35, 35}},
                                          {"y", {{"algo", "q-learning"}}, {35, 35, 35}}};
  const auto cs = compare_by_factor(configs, true);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_TRUE(cs[0].constant);
  EXPECT_EQ(cs[0].p_value, 1.0);
  EXPECT_EQ(cs[0].improvement.value, 0.5);
}

TEST(Comparisons, HolmOverTheFamilyAndThePowerFigures) {
  const std::vector<ConfigSample> configs{
      {"a", {{"algo", "sarsa"}, {"grid", "402"}}, {1, 2, 3, 4, 5, 6}},
      {"b", {{"algo", "q-learning"}, {"grid", "402"}}, {11, 12, 13, 14, 15, 16}},
      {"c", {{"algo", "sarsa"}, {"grid", "1602"}}, {1.5, 2.5, 3.5, 4.5, 5.5, 6.5}},
  };
  auto cs = compare_by_factor(configs, true);
  ASSERT_EQ(cs.size(), 2u);  // a-b (algo), a-c (grid); b-c differ in two
  std::vector<FactorComparison*> family{&cs[0], &cs[1]};
  holm_family(family);
  // Holm: the smaller p times 2, the larger times 1 (but never below the smaller's).
  const double lo = std::min(cs[0].p_value, cs[1].p_value);
  const double hi = std::max(cs[0].p_value, cs[1].p_value);
  EXPECT_DOUBLE_EQ(std::min(cs[0].p_holm, cs[1].p_holm), std::min(1.0, 2 * lo));
  EXPECT_DOUBLE_EQ(std::max(cs[0].p_holm, cs[1].p_holm), std::max(std::min(1.0, 2 * lo), hi));
  // Pooled SD of 1..6 and 11..16 is sd(1..6) = 1.8708; n = 6: MDD = 2.8016 * 1.8708 / sqrt(3).
  EXPECT_NEAR(cs[0].spread, 1.870829, 1e-5);
  EXPECT_NEAR(cs[0].mdd, 2.801585 * 1.870829 * std::sqrt(2.0 / 6.0), 1e-4);
  EXPECT_EQ(cs[0].seeds_needed, 2.0);  // a difference of 10 SDs/1.87: two seeds suffice
}

}  // namespace
}  // namespace pitch::report
