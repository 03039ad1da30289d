// What the report says about a comparison without evidence (tools/report/evidence_text.h):
// the seeds the observed difference would need, and, when the seeds already suffice, whether
// the correction over all comparisons withheld it or the rank test did not find it.
#include "tools/report/evidence_text.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pitch::report {
namespace {

stats::FactorComparison paired(double p, double holm, double seeds_needed, double alpha = 0.05) {
  stats::FactorComparison c;
  c.paired = true;
  c.pairs = 10;
  c.n_a = c.n_b = 10;
  c.p_value = p;
  c.p_holm = holm;
  c.mdd = 0.3344;
  c.seeds_needed = seeds_needed;
  c.difference = -0.25;
  c.alpha = alpha;
  return c;
}

TEST(EvidenceText, NumbersAndPValuesAsTheReportPrintsThem) {
  EXPECT_EQ(num(7), "7");
  EXPECT_EQ(num(0.33444), "0.334");
  EXPECT_EQ(num(18870.4), "18900");
  EXPECT_EQ(num(246.7), "247");
  EXPECT_EQ(num(NAN), "n/a");
  EXPECT_EQ(num(-INFINITY), "-inf");
  EXPECT_EQ(p_relation(0.0196), "= 0.020");
  EXPECT_EQ(p_relation(0.0004), "< 0.001");
}

TEST(EvidenceText, MoreSeedsNeededIsSaidWithTheirNumberAndTheLevel) {
  // The level is the one Holm applies first over a family of 47: 0.05 / 47.
  EXPECT_EQ(power_note(paired(0.2, 0.6, 31.2, 0.05 / 47), false),
            "; at these seeds and two-sided alpha = 0.00106 (0.05 over the family, as Holm "
            "applies it first) only a difference of about 0.334 would be detected with 80% "
            "power; the observed difference (0.25) would need about 31.2 seeds per "
            "configuration");
  EXPECT_EQ(power_note(paired(0.2, 0.2, 31.2), false),
            "; at these seeds and two-sided alpha = 0.05 only a difference of about 0.334 "
            "would be detected with 80% power; the observed difference (0.25) would need about "
            "31.2 seeds per configuration");
}

TEST(EvidenceText, EnoughSeedsByTheMeanButNotByTheRankTest) {
  EXPECT_EQ(power_note(paired(0.084, 0.25, 9), false),
            "; at these seeds and two-sided alpha = 0.05 only a difference of about 0.334 "
            "would be detected with 80% power; the observed difference (0.25) is above that by "
            "its mean and spread, but the rank test's corrected p (Holm p = 0.250) does not "
            "reach 0.05: the spread is uneven or the seeds too few for the exact test");
}

TEST(EvidenceText, ARankOnlyComparisonHasNoPowerFigures) {
  stats::FactorComparison c = paired(0.2, 0.6, 31);
  c.rank_only = true;  // a failure or a censored run: no means
  EXPECT_EQ(power_note(c, false), "");
}

TEST(EvidenceText, ACensoredFigureHasNoPowerFigures) {
  EXPECT_EQ(power_note(paired(0.2, 0.6, 31), true), "");
}

}  // namespace
}  // namespace pitch::report
