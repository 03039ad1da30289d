// What the report says about a comparison without evidence (tools/report/evidence_text.h):
// the seeds the observed difference would need, and, when the seeds already suffice, whether
// the correction over all comparisons withheld it or the rank test did not find it.
#include "tools/report/evidence_text.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pitch::report {
namespace {

FactorComparison paired(double p, double holm, double seeds_needed) {
  FactorComparison c;
  c.paired = true;
  c.pairs = 10;
  c.n_a = c.n_b = 10;
  c.p_value = p;
  c.p_holm = holm;
  c.mdd = 0.3344;
  c.seeds_needed = seeds_needed;
  return c;
}

TEST(EvidenceText, NumbersAndPValuesAsTheReportPrintsThem) {
  EXPECT_EQ(num(7), "7");
  EXPECT_EQ(num(0.33444), "0.3344");
  EXPECT_EQ(num(NAN), "n/a");
  EXPECT_EQ(num(-INFINITY), "-inf");
  EXPECT_EQ(p_relation(0.0196), "= 0.020");
  EXPECT_EQ(p_relation(0.0004), "< 0.001");
}

TEST(EvidenceText, MoreSeedsNeededIsSaidWithTheirNumber) {
  EXPECT_EQ(power_note(paired(0.2, 0.6, 31.2), false),
            "; at these seeds only a difference of about 0.3344 would be detected with 80% "
            "power; the observed one would need about 31.2 seeds per configuration");
}

TEST(EvidenceText, EnoughSeedsButTheCorrectionWithheldIt) {
  // The keepaway sweep's lambda comparison: p 0.020 alone, 0.059 after Holm, 7 seeds would do.
  EXPECT_EQ(power_note(paired(0.0196, 0.0588, 7), false),
            "; at these seeds only a difference of about 0.3344 would be detected with 80% "
            "power; the observed difference is larger than that: this test alone finds it (p = "
            "0.020), the correction over all of the report's comparisons does not (Holm p = "
            "0.059); a study planned around this one comparison would need about 7 seeds per "
            "configuration");
}

TEST(EvidenceText, EnoughSeedsByTheMeanButNotByTheRankTest) {
  EXPECT_EQ(power_note(paired(0.084, 0.25, 9), false),
            "; at these seeds only a difference of about 0.3344 would be detected with 80% "
            "power; by its mean and spread the observed difference would need about 9 seeds per "
            "configuration, but the rank test at these 10 does not find it (p = 0.084)");
}

TEST(EvidenceText, ACensoredFigureHasNoPowerFigures) {
  EXPECT_EQ(power_note(paired(0.2, 0.6, 31), true), "");
}

}  // namespace
}  // namespace pitch::report
