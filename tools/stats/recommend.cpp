#include "tools/stats/recommend.h"

#include <algorithm>
#include <cmath>

namespace pitch::stats {

Recommendation recommend(const FactorComparison& c) {
  Recommendation r;
  const bool a_better = c.improvement.value >= 0.5;
  r.better = a_better ? c.level_a : c.level_b;
  r.worse = a_better ? c.level_b : c.level_a;
  r.p_better = a_better ? c.improvement
                        : Estimate{1.0 - c.improvement.value,
                                   {1.0 - c.improvement.ci.hi, 1.0 - c.improvement.ci.lo}};
  r.seeds = std::min(c.n_a, c.n_b);
  r.p_holm = c.p_holm;
  r.difference = std::fabs(c.difference);
  r.seeds_needed = c.seeds_needed;
  r.mdd = c.mdd;
  r.rank_seeds_needed = c.rank_seeds_needed;
  if (c.no_events) {
    r.verdict = Verdict::kNoEvents;
  } else if (c.constant) {
    r.verdict = Verdict::kEqual;
  } else if (r.seeds < 3) {
    r.verdict = Verdict::kTooFewSeeds;
  } else if (c.p_holm < 0.05) {
    r.verdict = Verdict::kUse;
    r.strength = c.p_holm < 0.01 ? "strong" : "moderate";
  } else {
    r.verdict = Verdict::kCannotDecide;
  }
  return r;
}

std::string evidence_word(const Recommendation& r) {
  switch (r.verdict) {
    case Verdict::kUse:
      return r.strength;
    case Verdict::kCannotDecide:
      return "none";
    case Verdict::kNoEvents:
      return "none (no run got there)";
    case Verdict::kEqual:
      return "equal";
    case Verdict::kTooFewSeeds:
      return "too few seeds";
  }
  return "none";
}

}  // namespace pitch::stats
