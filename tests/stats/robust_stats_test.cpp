// Bootstrap, Kaplan-Meier and the family/power helpers of pitch::stats against values
// computed independently: by hand, from R's published survfit output, or by exact enumeration
// of the bootstrap distribution in plain Python (the script is quoted where its numbers are used).
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "tools/stats/bootstrap.h"
#include "tools/stats/stats.h"
#include "tools/stats/survival.h"

namespace pitch::stats {
namespace {

double mean_of(std::span<const double> x) {
  return mean(x);
}

TEST(RobustStats, InterquartileMeanCutsAQuarterEachSide) {
  const std::vector<double> x{10, 1, 9, 2, 8, 3, 7, 4, 6, 5};  // n = 10: cut 2 each side
  EXPECT_DOUBLE_EQ(iqm(x), 5.5);
  const std::vector<double> outlier{1, 2, 3, 1000};  // n = 4: cut 1 each side
  EXPECT_DOUBLE_EQ(iqm(outlier), 2.5);
  const std::vector<double> three{1, 2, 30};  // n = 3: nothing cut
  EXPECT_DOUBLE_EQ(iqm(three), 11.0);
  EXPECT_TRUE(std::isnan(iqm(std::vector<double>{})));
}

TEST(RobustStats, HolmByHand) {
  // Sorted: .005 (x4 = .02), .01 (x3 = .03), .03 (x2 = .06), .04 (x1 = .04 -> running max .06).
  const std::vector<double> p{0.01, 0.04, 0.03, 0.005};
  const auto adj = holm_adjust(p);
  ASSERT_EQ(adj.size(), 4u);
  EXPECT_NEAR(adj[0], 0.03, 1e-12);
  EXPECT_NEAR(adj[1], 0.06, 1e-12);
  EXPECT_NEAR(adj[2], 0.06, 1e-12);
  EXPECT_NEAR(adj[3], 0.02, 1e-12);
  const auto capped = holm_adjust(std::vector<double>{0.6, 0.7});
  EXPECT_DOUBLE_EQ(capped[0], 1.0);
  EXPECT_DOUBLE_EQ(capped[1], 1.0);
}

TEST(RobustStats, MinimumDetectableDifferenceByHand) {
  // z_.975 + z_.8 = 1.959964 + 0.841621 = 2.801585.
  EXPECT_NEAR(minimum_detectable_difference(1.0, 10), 2.801585 * std::sqrt(0.2), 1e-5);
  EXPECT_NEAR(minimum_detectable_difference(1.0, 10, true), 2.801585 * std::sqrt(0.1), 1e-5);
  // 0.11 spread, 0.05 difference: 2 (2.801585 * 0.11 / 0.05)^2 = 75.98 -> 76 seeds per group.
  EXPECT_EQ(seeds_for_difference(0.05, 0.11), 76.0);
  EXPECT_TRUE(std::isinf(minimum_detectable_difference(1.0, 0)));
}

TEST(RobustStats, SeedsForAProbabilityOfImprovementAgainstNoether) {
  // Noether (1987), two equal groups: n = (z_{1-alpha/2} + z_.8)^2 / (6 (p - 1/2)^2) per group,
  // computed independently with Python's statistics.NormalDist: 20.930345958 at p = 0.75 and
  // alpha 0.05; 10.415337218 at p = 0.11 and alpha 0.025 (a family of 2; |p - 1/2| = 0.39).
  EXPECT_EQ(seeds_for_probability(0.75), 21.0);
  EXPECT_EQ(seeds_for_probability(0.11, 0.025), 11.0);
  EXPECT_EQ(seeds_for_probability(0.25), seeds_for_probability(0.75));  // either direction
  // Even P = 1 needs ceil(7.848863 / 1.5) = 6 seeds a side at alpha 0.05.
  EXPECT_EQ(seeds_for_probability(1.0), 6.0);
  EXPECT_TRUE(std::isinf(seeds_for_probability(0.5)));
}

TEST(RobustStats, PerformanceProfile) {
  const std::vector<double> x{0.1, 0.4, 0.4, 0.9};
  const std::vector<double> tau{0.0, 0.4, 1.0};
  EXPECT_EQ(performance_profile(x, tau), (std::vector<double>{1.0, 0.25, 0.0}));
  EXPECT_EQ(performance_profile(x, tau, true), (std::vector<double>{0.0, 0.75, 1.0}));
}

TEST(RobustStats, ProbabilityOfImprovementByHand) {
  // Pairs of {1,2,3} over {2,2,0}: 1 beats 0; 2 ties 2 twice and beats 0; 3 beats all -> 6/9.
  const std::vector<double> x{1, 2, 3}, y{2, 2, 0};
  EXPECT_NEAR(probability_of_improvement(x, y), 6.0 / 9.0, 1e-12);
  EXPECT_NEAR(probability_of_improvement(x, y, true), 1.0 - 6.0 / 9.0, 1e-12);
  const auto e = probability_of_improvement_ci(x, y);
  EXPECT_NEAR(e.value, 6.0 / 9.0, 1e-12);
  EXPECT_GE(e.ci.lo, 0.0);
  EXPECT_LE(e.ci.hi, 1.0);
  EXPECT_LE(e.ci.lo, e.value);
  EXPECT_GE(e.ci.hi, e.value);
  // Every x above every y: the value and its whole interval are 1 (never above it).
  const std::vector<double> hi{5, 6, 7}, lo{1, 2};
  for (auto method : {BootstrapMethod::kPercentile, BootstrapMethod::kBCa}) {
    BootstrapOptions o;
    o.method = method;
    const auto sure = probability_of_improvement_ci(hi, lo, false, o);
    EXPECT_EQ(sure.value, 1.0);
    EXPECT_EQ(sure.ci.lo, 1.0);
    EXPECT_EQ(sure.ci.hi, 1.0);
  }
}

// Reference: the exact bootstrap distribution of the mean of x (all 7^7 = 823,543 resamples,
// equally likely), in plain Python:
//   reps = sorted(sum(c)/7 for c in itertools.product(x, repeat=7))
//   percentile 95%: the 2.5% and 97.5% quantiles of reps -> 1.6714, 11.4
//   BCa: z0 = Phi^-1(share of reps < mean) = 0.10094, a (jackknife) = 0.089177,
//        adjusted quantiles of reps -> 2.2571, 13.7286
// A Monte Carlo bootstrap of 20,000 resamples lands near them.
TEST(Bootstrap, PercentileAndBcaAgreeWithTheExactBootstrapDistribution) {
  const std::vector<double> x{0.3, 0.9, 1.7, 2.8, 4.6, 9.5, 21.0};
  BootstrapOptions o;
  o.resamples = 20000;
  o.seed = 20261215;
  const auto pct = bootstrap(x, mean_of, o);
  EXPECT_NEAR(pct.value, mean(x), 1e-12);
  EXPECT_NEAR(pct.ci.lo, 1.6714, 0.2);
  EXPECT_NEAR(pct.ci.hi, 11.4, 0.5);
  o.method = BootstrapMethod::kBCa;
  const auto bca = bootstrap(x, mean_of, o);
  EXPECT_NEAR(bca.ci.lo, 2.2571, 0.2);
  EXPECT_NEAR(bca.ci.hi, 13.7286, 0.6);
  // BCa moves this right-skewed interval to the right of the percentile one.
  EXPECT_GT(bca.ci.lo, pct.ci.lo + 0.3);
  EXPECT_GT(bca.ci.hi, pct.ci.hi + 1.0);
}

TEST(Bootstrap, SeededAndReproducible) {
  const std::vector<double> x{3, 1, 4, 1, 5, 9, 2, 6};
  BootstrapOptions a;
  a.seed = 7;
  const auto e1 = bootstrap(x, mean_of, a);
  const auto e2 = bootstrap(x, mean_of, a);
  EXPECT_EQ(e1.ci.lo, e2.ci.lo);
  EXPECT_EQ(e1.ci.hi, e2.ci.hi);
  BootstrapOptions b = a;
  b.seed = 8;
  const auto e3 = bootstrap(x, mean_of, b);
  EXPECT_TRUE(e3.ci.lo != e1.ci.lo || e3.ci.hi != e1.ci.hi);
}

TEST(Bootstrap, IntervalsStayInTheSupportAtItsEdge) {
  // Counts piled at zero and ratios piled at one: a t-interval leaves the support here.
  const std::vector<double> counts{0, 0, 0, 0, 0, 1};
  const std::vector<double> ratios{1, 1, 1, 1, 0.9};
  EXPECT_LT(mean_ci(counts).lo, 0.0);  // the old interval, for contrast
  EXPECT_GT(mean_ci(ratios).hi, 1.0);
  for (auto method : {BootstrapMethod::kPercentile, BootstrapMethod::kBCa}) {
    BootstrapOptions o;
    o.method = method;
    for (const Statistic& s : {Statistic(mean_of), Statistic(iqm), Statistic(median)}) {
      const auto c = bootstrap(counts, s, o);
      EXPECT_GE(c.ci.lo, 0.0);
      EXPECT_LE(c.ci.hi, 1.0);
      const auto r = bootstrap(ratios, s, o);
      EXPECT_GE(r.ci.lo, 0.9);
      EXPECT_LE(r.ci.hi, 1.0);
    }
  }
}

TEST(Bootstrap, DegenerateSamples) {
  const std::vector<double> one{4.0};
  const auto e = bootstrap(one, mean_of);
  EXPECT_EQ(e.value, 4.0);
  EXPECT_EQ(e.ci.lo, 4.0);
  EXPECT_EQ(e.ci.hi, 4.0);
  BootstrapOptions bca;
  bca.method = BootstrapMethod::kBCa;
  const std::vector<double> flat{2, 2, 2};
  const auto f = bootstrap(flat, mean_of, bca);
  EXPECT_EQ(f.ci.lo, 2.0);
  EXPECT_EQ(f.ci.hi, 2.0);
  EXPECT_TRUE(std::isnan(bootstrap(std::vector<double>{}, mean_of).value));
}

TEST(Bootstrap, StratifiedKeepsEachStratumsSize) {
  // Two strata far apart: a stratified replicate always holds 3 of each, so the pooled mean
  // can only move by the within-stratum spread; unstratified it would swing much wider.
  const std::vector<std::vector<double>> strata{{0, 1, 2}, {100, 101, 102}};
  const auto e = bootstrap(strata, mean_of);
  EXPECT_DOUBLE_EQ(e.value, 51.0);
  EXPECT_GE(e.ci.lo, 50.0 - 1e-12);  // min: (0+0+0 + 100*3) / 6
  EXPECT_LE(e.ci.hi, 52.0 + 1e-12);  // max: (2*3 + 102*3) / 6
  std::vector<double> pooled{0, 1, 2, 100, 101, 102};
  const auto wide = bootstrap(pooled, mean_of);
  EXPECT_LT(wide.ci.lo, 40.0);
}

// R, survival package: survfit(Surv(time, status) ~ x, data = aml) prints
//   x=Maintained    n 11  events 7  median 31  0.95LCL 18  0.95UCL NA
//   x=Nonmaintained n 12  events 11 median 23  0.95LCL  8  0.95UCL NA
TEST(Bootstrap, PerformanceProfileBandIsBinomialAndMonotone) {
  // 20 runs, 10 above the threshold: each replicate's share is Binomial(20, 0.5) / 20, whose
  // 2.5% and 97.5% quantiles are 0.30 and 0.70 (binom.ppf). Every replicate's profile falls
  // with the threshold, so do the band's ends; past the largest value share and band are 0.
  std::vector<double> x;
  for (int i = 1; i <= 20; ++i) x.push_back(i);
  const std::vector<double> tau = {0.0, 5.5, 10.5, 15.5, 25.0};
  BootstrapOptions o;
  o.resamples = 4000;
  o.seed = 7;
  const ProfileEstimate p = performance_profile_ci(x, tau, false, o);
  EXPECT_EQ(p.share, performance_profile(x, tau));
  EXPECT_NEAR(p.lower[2], 0.30, 0.051);
  EXPECT_NEAR(p.upper[2], 0.70, 0.051);
  EXPECT_EQ(p.lower[0], 1.0);
  EXPECT_EQ(p.upper[0], 1.0);
  EXPECT_EQ(p.lower[4], 0.0);
  EXPECT_EQ(p.upper[4], 0.0);
  for (std::size_t i = 0; i < tau.size(); ++i) {
    EXPECT_LE(p.lower[i], p.share[i]);
    EXPECT_GE(p.upper[i], p.share[i]);
    if (i > 0) {
      EXPECT_LE(p.lower[i], p.lower[i - 1]);
      EXPECT_LE(p.upper[i], p.upper[i - 1]);
    }
  }
  // Lower is better: the share at or below, and runs that never got there (+inf) never count.
  x.push_back(std::numeric_limits<double>::infinity());
  const ProfileEstimate q = performance_profile_ci(x, tau, true, o);
  EXPECT_DOUBLE_EQ(q.share[4], 20.0 / 21.0);
  EXPECT_LT(q.upper[4], 1.0 + 1e-12);
}

TEST(KaplanMeier, MatchesRSurvfitOnTheAmlData) {
  const std::vector<TimeToEvent> maintained{{9, true},   {13, true},  {13, false}, {18, true},
                                            {23, true},  {28, false}, {31, true},  {34, true},
                                            {45, false}, {48, true},  {161, false}};
  const auto m = kaplan_meier(maintained);
  EXPECT_EQ(m.n, 11);
  EXPECT_EQ(m.events, 7);
  EXPECT_EQ(m.median, 31.0);
  EXPECT_EQ(m.median_ci.lo, 18.0);
  EXPECT_TRUE(std::isinf(m.median_ci.hi));
  // S(t) by hand: 10/11, *9/10, *7/8, *6/7, *4/5, ...
  ASSERT_GE(m.steps.size(), 5u);
  EXPECT_NEAR(m.steps[1].survival, 10.0 / 11.0 * 0.9, 1e-12);
  EXPECT_EQ(m.steps[2].at_risk, 8);
  EXPECT_NEAR(m.steps[4].survival, 10.0 / 11 * 0.9 * 7 / 8 * 6 / 7 * 4 / 5, 1e-12);
  const std::vector<TimeToEvent> nonmaintained{{5, true},  {5, true},   {8, true},  {8, true},
                                               {12, true}, {16, false}, {23, true}, {27, true},
                                               {30, true}, {33, true},  {43, true}, {45, true}};
  const auto nm = kaplan_meier(nonmaintained);
  EXPECT_EQ(nm.events, 11);
  EXPECT_EQ(nm.median, 23.0);
  EXPECT_EQ(nm.median_ci.lo, 8.0);
  EXPECT_TRUE(std::isinf(nm.median_ci.hi));
  EXPECT_EQ(nm.steps.back().survival, 0.0);
  for (const auto& s : nm.steps) {
    EXPECT_GE(s.band.lo, 0.0);
    EXPECT_LE(s.band.hi, 1.0);
    EXPECT_LE(s.band.lo, s.survival);
    EXPECT_GE(s.band.hi, s.survival);
  }
}

TEST(KaplanMeier, CensoredRunsAreNotAveragedIn) {
  // Two of five runs never converged within 100 episodes: the median is an observed time,
  // not pulled toward 101; with three of five never converging, there is no median.
  const std::vector<TimeToEvent> two_censored{
      {10, true}, {20, true}, {30, true}, {100, false}, {100, false}};
  const auto km = kaplan_meier(two_censored);
  EXPECT_EQ(km.median, 30.0);
  EXPECT_EQ(km.events, 3);
  const std::vector<TimeToEvent> three_censored{
      {10, true}, {20, true}, {100, false}, {100, false}, {100, false}};
  EXPECT_TRUE(std::isinf(kaplan_meier(three_censored).median));
  // Exactly half surviving on a stretch: R's midpoint rule.
  const std::vector<TimeToEvent> half{{10, true}, {20, true}, {30, true}, {40, true}};
  EXPECT_EQ(kaplan_meier(half).median, 25.0);
  EXPECT_TRUE(std::isnan(kaplan_meier({}).median));
}

}  // namespace
}  // namespace pitch::stats
