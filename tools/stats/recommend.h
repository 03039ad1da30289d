// pitch::stats recommend: the decision one comparison supports, as a typed result (which
// level to use and how sure, or why it cannot be decided), apart from the words a document
// puts around it.
#pragma once

#include <cstddef>
#include <string>

#include "tools/stats/comparisons.h"

namespace pitch::stats {

/// What a comparison lets a reader do.
enum class Verdict {
  kUse,           ///< one level is better: strong (Holm p < 0.01) or moderate (< 0.05) evidence
  kCannotDecide,  ///< no evidence at these seeds (the power figures say what would)
  kNoEvents,      ///< a "time to" figure no run of either side reached within the horizon
  kEqual,         ///< every run of both gives the same value: nothing to test
  kTooFewSeeds,   ///< fewer than 3 seeds on a side
};

/// The decision of one comparison, oriented to the better level.
struct Recommendation {
  Verdict verdict = Verdict::kCannotDecide;
  std::string strength;  ///< kUse: "strong" or "moderate"; otherwise ""
  std::string better;    ///< the level with P(better) > 0.5 (a's on a tie)
  std::string worse;
  Estimate p_better;          ///< P(better beats worse) with its interval, >= 0.5
  std::size_t seeds = 0;      ///< the smaller side's runs
  double p_holm = 1.0;        ///< the corrected p the verdict uses
  double difference = 0.0;    ///< |observed difference| (NaN for a rank-only comparison)
  double seeds_needed = 0.0;  ///< per configuration, at the level applied (NaN: rank-only)
  double mdd = 0.0;           ///< minimum detectable difference at these seeds (NaN: rank-only)
  /// Rank-only: seeds per configuration to detect the observed P(better) (Noether); else NaN.
  double rank_seeds_needed = 0.0;
};

/// The decision `c` supports with its corrected p (p_holm, set by holm_family): pure, the same
/// comparison always gives the same recommendation.
Recommendation recommend(const FactorComparison& c);

/// "strong", "moderate", "none", "equal", "too few seeds" or "none (no run got there)".
std::string evidence_word(const Recommendation& r);

}  // namespace pitch::stats
