// Which configurations a report compares: one factor at a time, inside one problem, with a
// Holm-corrected family.
#include "tools/stats/comparisons.h"

#include "tools/stats/stats.h"
#include "tools/stats/survival.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pitch::stats {
namespace {

TEST(Comparisons, OnlyConfigurationsThatDifferInOneFactor) {
  // The best (B) and the runner-up (A) differ in algorithm AND grid: never compared. A-C is an
  // algorithm comparison at grid 402, B-C a grid comparison for optimized-sarsa.
  const std::vector<ConfigSample> configs{
      {"sarsa_402", {{"algo", "sarsa"}, {"grid", "402"}}, {10, 11, 12, 13}, {}},
      {"optimized-sarsa_1602", {{"algo", "optimized-sarsa"}, {"grid", "1602"}}, {5, 6, 7, 8}, {}},
      {"optimized-sarsa_402", {{"algo", "optimized-sarsa"}, {"grid", "402"}}, {20, 21, 22, 23}, {}},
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
  // Described by different factors (two sweeps): not one factor apart, whatever the values.
  EXPECT_EQ(single_difference({{"algo", "sarsa"}, {"areas", "402"}}, {{"areas", "402"}}), "");
  EXPECT_EQ(single_difference({{"areas", "402"}}, {{"algo", "sarsa"}, {"areas", "402"}}), "");
  EXPECT_EQ(single_difference({{"a", "1"}}, {{"b", "1"}}), "");
}

TEST(Comparisons, ConstantSeriesIsNotTested) {
  const std::vector<ConfigSample> configs{{"x", {{"algo", "sarsa"}}, {35, 35, 35}, {}},
                                          {"y", {{"algo", "q-learning"}}, {35, 35, 35}, {}}};
  const auto cs = compare_by_factor(configs, true);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_TRUE(cs[0].constant);
  EXPECT_EQ(cs[0].p_value, 1.0);
  EXPECT_EQ(cs[0].improvement.value, 0.5);
}

TEST(Comparisons, HolmOverTheFamilyAndThePowerFigures) {
  const std::vector<ConfigSample> configs{
      {"a", {{"algo", "sarsa"}, {"grid", "402"}}, {1, 2, 3, 4, 5, 6}, {}},
      {"b", {{"algo", "q-learning"}, {"grid", "402"}}, {11, 12, 13, 14, 15, 16}, {}},
      {"c", {{"algo", "sarsa"}, {"grid", "1602"}}, {1.5, 2.5, 3.5, 4.5, 5.5, 6.5}, {}},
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
  // Pooled SD of 1..6 and 11..16 is sd(1..6) = 1.8708; n = 6, at the level Holm applies first
  // (0.05 / 2): MDD = (z(1 - 0.0125) + z(0.8)) * 1.8708 / sqrt(3) = 3.0830 * 1.8708 / sqrt(3)
  // (Python's statistics.NormalDist: 3.330046...).
  EXPECT_NEAR(cs[0].spread, 1.870829, 1e-5);
  EXPECT_DOUBLE_EQ(cs[0].alpha, 0.025);
  EXPECT_NEAR(cs[0].mdd, 3.0830240 * 1.870829 * std::sqrt(2.0 / 6.0), 1e-4);
  EXPECT_EQ(cs[0].seeds_needed, 2.0);  // a difference of 10 SDs/1.87: two seeds suffice
}

TEST(Comparisons, SameSeedsArePairedBySeed) {
  // R's wilcox.test example (depression scores, paired): the x - y differences below have
  // V = 40 and an exact two-sided p of 0.0390625 (2 * 10 / 512, counted over the 2^9 sign
  // patterns by hand-written enumeration). The seeds are given in another order on one side.
  const std::vector<double> x{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  ConfigSample a{"a", {{"algo", "sarsa"}}, x, {1, 2, 3, 4, 5, 6, 7, 8, 9}};
  ConfigSample b{"b", {{"algo", "optimized-sarsa"}}, {}, {}};
  for (int i = 8; i >= 0; --i) {
    b.x.push_back(y[static_cast<std::size_t>(i)]);
    b.seeds.push_back(static_cast<std::uint64_t>(i + 1));
  }
  const auto cs = compare_by_factor({a, b}, false);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_TRUE(cs[0].paired);
  EXPECT_EQ(cs[0].pairs, 9u);
  EXPECT_NEAR(cs[0].p_value, 0.0390625, 1e-12);
  double sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += x[i] - y[i];
  EXPECT_NEAR(cs[0].mean_difference.value, sum / 9.0, 1e-12);
  EXPECT_LE(cs[0].mean_difference.ci.lo, cs[0].mean_difference.value);
  EXPECT_GE(cs[0].mean_difference.ci.hi, cs[0].mean_difference.value);
  // The power figures use the spread of the differences: MDD = 2.8016 sd(d) / sqrt(9).
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i) d.push_back(x[i] - y[i]);
  EXPECT_NEAR(cs[0].spread, sd(d), 1e-12);
  EXPECT_NEAR(cs[0].mdd, 2.801585 * sd(d) / 3.0, 1e-4);

  // Unpaired when the seeds differ, are missing, repeat, or pairing is not allowed.
  ConfigSample c = b;
  c.seeds.back() = 99;
  EXPECT_FALSE(compare_by_factor({a, c}, false)[0].paired);
  ConfigSample no_seeds = b;
  no_seeds.seeds.clear();
  EXPECT_FALSE(compare_by_factor({a, no_seeds}, false)[0].paired);
  ConfigSample twice = a;
  twice.seeds[1] = 1;
  EXPECT_TRUE(paired_differences(twice, b).empty());
  EXPECT_TRUE(paired_differences(b, twice).empty());
  EXPECT_FALSE(compare_by_factor({a, b}, false, {}, false)[0].paired);
  EXPECT_EQ(paired_differences(a, b).size(), 9u);
}

TEST(WilcoxonSignedRank, AgainstEnumerationWithTiesAndZeros) {
  // d = 1, -1, 2, 2, 0, 3, -0.5, 4: the zero is dropped; |d| midranks 1 (0.5), 2.5, 2.5, 4.5,
  // 4.5, 6, 7, so V = 2.5 + 4.5 + 4.5 + 6 + 7 = 24.5; enumerating the 2^7 sign patterns (a
  // separate script) gives 6 of 128 with V >= 24.5: p = 2 * 6 / 128 = 0.09375.
  const std::vector<double> d{1, -1, 2, 2, 0, 3, -0.5, 4};
  const TestResult r = wilcoxon_signed_rank(d);
  EXPECT_DOUBLE_EQ(r.statistic, 24.5);
  EXPECT_NEAR(r.p_value, 0.09375, 1e-12);
  EXPECT_EQ(wilcoxon_signed_rank(std::vector<double>{0, 0, 0}).p_value, 1.0);
  // All positive, n = 5: exact p = 2 / 32.
  EXPECT_NEAR(wilcoxon_signed_rank(std::vector<double>{1, 2, 3, 4, 5}).p_value, 0.0625, 1e-12);
}

}  // namespace
}  // namespace pitch::stats

namespace pitch::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Adversarial: an arm whose greedy path fails (+inf: the worst value, runs::ranked_value) in 8
// of 10 seeds, its two successes short ones, against an arm that always reaches the ball in 40.
// The failures rank it last: it never looks better than the arm that always reaches.
TEST(Comparisons, AnArmThatMostlyFailsRanksWorse) {
  const std::vector<std::uint64_t> seeds = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const std::vector<ConfigSample> configs{
      {"fails", {{"algo", "x"}}, {kInf, kInf, 30, kInf, kInf, kInf, 31, kInf, kInf, kInf}, seeds},
      {"reaches", {{"algo", "y"}}, {40, 41, 40, 42, 40, 40, 41, 40, 43, 40}, seeds},
  };
  const auto cs = compare_by_factor(configs, true);
  ASSERT_EQ(cs.size(), 1u);
  const FactorComparison& c = cs[0];
  EXPECT_TRUE(c.rank_only);
  EXPECT_FALSE(c.paired);  // no per-seed difference of a failure
  EXPECT_EQ(c.reached_a, 2u);
  EXPECT_EQ(c.reached_b, 10u);
  EXPECT_NEAR(c.improvement.value, 0.2, 1e-12);  // only its two successes beat the other arm
  EXPECT_LE(c.improvement.ci.hi, 0.5);
  EXPECT_LT(c.p_value, 0.05);
  EXPECT_TRUE(std::isnan(c.iqm_difference.value));
  EXPECT_TRUE(std::isnan(c.mdd));  // no means, so no power figures
}

// Adversarial: two arms where no run converged, one with 4x the budget on the axis compared
// (optimized SARSA's K = 4 copies). Censored at the common horizon (the smaller budget) they
// are all tied: no evidence, whatever the budgets.
TEST(Comparisons, NoEventsBeforeTheCommonHorizonIsNoEvidence) {
  ConfigSample a{"sarsa", {{"algo", "sarsa"}}, std::vector<double>(8, kInf), {}};
  ConfigSample b{"optimized", {{"algo", "optimized"}}, std::vector<double>(8, kInf), {}};
  for (int i = 0; i < 8; ++i) {
    a.horizon.push_back(1000 + i);
    b.horizon.push_back(4000 + 4 * i);
  }
  const auto cs = compare_by_factor({a, b}, true);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_TRUE(cs[0].no_events);
  EXPECT_DOUBLE_EQ(cs[0].horizon, 1000);
  EXPECT_DOUBLE_EQ(cs[0].p_value, 1.0);
  EXPECT_DOUBLE_EQ(cs[0].improvement.value, 0.5);
  EXPECT_EQ(cs[0].test, "gehan");
}

// An event after the smaller arm's budget is not evidence: the larger-budget arm converged
// only beyond what the other could have seen, so censored at the horizon both tie.
TEST(Comparisons, EventsPastTheCommonHorizonAreCensoredThere) {
  ConfigSample a{
      "small", {{"b", "1"}}, std::vector<double>(6, kInf), {}, std::vector<double>(6, 100)};
  ConfigSample b{
      "large", {{"b", "4"}}, {150, 200, 250, 300, 350, 380}, {}, std::vector<double>(6, 400)};
  const auto cs = compare_by_factor({a, b}, true);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_TRUE(cs[0].no_events);
  EXPECT_EQ(cs[0].reached_b, 0u);
  // With events before the horizon, Gehan's test finds the faster arm.
  b.x = {10, 12, 14, 16, 18, 20};
  const auto faster = compare_by_factor({a, b}, true);
  EXPECT_FALSE(faster[0].no_events);
  EXPECT_EQ(faster[0].reached_b, 6u);
  EXPECT_NEAR(faster[0].improvement.value, 0.0, 1e-12);
  EXPECT_LT(faster[0].p_value, 0.01);
}

// The power figures at the level Holm applies first, alpha / m, against an independent
// computation (Python's statistics.NormalDist: (z(1 - a/2) + z(0.8)) sd sqrt(1/n) at
// a = 0.05/47, sd 1, n = 80 paired seeds = 0.46003740036301355; seeds for a difference of 0.05
// at sd 0.2 = ceil(((z + z') 0.2 / 0.05)^2) = 271).
TEST(Comparisons, PowerIsAtTheAlphaHolmApplies) {
  std::vector<FactorComparison> family(47);
  std::vector<FactorComparison*> members;
  for (auto& c : family) {
    c.paired = true;
    c.pairs = 80;
    c.spread = 1.0;
    c.difference = 0.05;
    c.p_value = 0.5;
    members.push_back(&c);
  }
  family[1].spread = 0.2;
  holm_family(members);
  EXPECT_NEAR(family[0].alpha, 0.05 / 47, 1e-15);
  EXPECT_NEAR(family[0].mdd, 0.46003740036301355, 1e-9);
  EXPECT_DOUBLE_EQ(family[1].seeds_needed, 271);
  // One comparison alone is tested at 0.05: the figure is smaller.
  std::vector<FactorComparison*> one = {&family[2]};
  holm_family(one);
  EXPECT_DOUBLE_EQ(family[2].alpha, 0.05);
  EXPECT_LT(family[2].mdd, family[0].mdd);
}

}  // namespace
}  // namespace pitch::stats

namespace pitch::stats {
namespace {

// Gehan's test with every censored time at one horizon beyond every event is the Mann-Whitney
// test with the censored runs tied last, without its continuity correction: z = (U - n_a n_b / 2)
// / sqrt(n_a n_b / 12 (N + 1 - sum(t^3 - t) / (N (N - 1)))), computed here by hand.
TEST(Survival, GehanAtACommonHorizonIsTheTiedRankTest) {
  std::vector<TimeToEvent> a(6, {100, false});
  std::vector<TimeToEvent> b;
  for (double t : {10, 12, 14, 16, 18, 20}) b.push_back({t, true});
  const SurvivalTest g = gehan_test(a, b);
  // U of a: every a beats no b (all later), ties among the 6 censored: U = 36, mean 18.
  const double z = (36.0 - 18.0) / std::sqrt(36.0 / 12.0 * (13.0 - 210.0 / 132.0));
  EXPECT_NEAR(g.z, z, 1e-12);
  EXPECT_EQ(g.events, 6);
  EXPECT_GT(g.statistic, 0.0);  // a later
  // No event at all: nothing is definitely before anything, no evidence.
  const SurvivalTest none =
      gehan_test(std::vector<TimeToEvent>(3, {5, false}), std::vector<TimeToEvent>(3, {5, false}));
  EXPECT_EQ(none.events, 0);
  EXPECT_DOUBLE_EQ(none.p_value, 1.0);
}

}  // namespace
}  // namespace pitch::stats
