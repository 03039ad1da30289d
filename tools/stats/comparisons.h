// pitch::stats comparisons: which configurations a report may compare, and how.
//
// A decision factor (algorithm, grid, beta, ...) is judged only between configurations that
// differ in that factor alone, inside one problem (one experiment kind): "optimized-sarsa on
// 402 areas vs optimized-sarsa on 1602 areas" is a grid comparison, never an algorithm one, and
// two configurations that differ in two factors are never compared at all. Every comparison
// gives the probability of improvement with a bootstrap interval, the difference of the
// interquartile means with its interval, a two-sided Mann-Whitney p-value, Holm-adjusted over
// its family of comparisons, and the minimum detectable difference at the seeds used and the
// level Holm applies. A failure (+-inf) makes a comparison rank-only; a "time to" figure is
// censored at the two sides' common horizon and tested by Gehan's test. When both configurations
// ran the same seeds (a sweep gives every configuration the same seeds, and a seed fixes the
// kick-offs, placements and evaluation episodes), the design is paired: the p-value is Wilcoxon's
// signed-rank test of the per-seed differences, the interval is a bootstrap over seeds of their
// mean, and the power figures use the spread of the differences.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "tools/stats/bootstrap.h"

namespace pitch::stats {

/// One configuration's values of one figure (one per run).
struct ConfigSample {
  std::string label;
  std::map<std::string, std::string> values;  ///< factor -> level
  std::vector<double> x;
  std::vector<std::uint64_t> seeds;  ///< the seed of each value (empty: unknown, never paired)
  /// A "time to" figure: each run's budget on the figure's axis (the horizon it was watched up
  /// to); x is then the time it happened, or +inf when it did not (censored). Empty for other
  /// figures.
  std::vector<double> horizon{};
};

/// Two configurations that differ in `factor` alone.
struct FactorComparison {
  std::string factor;
  std::string level_a, level_b;              ///< a's and b's level of the factor
  std::map<std::string, std::string> fixed;  ///< the other factors, held equal
  std::string label_a, label_b;
  std::size_t n_a = 0, n_b = 0;
  Estimate improvement;       ///< P(a better than b) + ties / 2, in [0, 1]
  Estimate iqm_difference;    ///< IQM(a) - IQM(b), stratified bootstrap interval
  bool paired = false;        ///< the same seeds on both sides: a paired design
  std::size_t pairs = 0;      ///< paired: the number of seeds
  Estimate mean_difference;   ///< paired: mean over seeds of a - b, bootstrap over seeds
  double p_value = 1.0;       ///< Mann-Whitney U (paired: Wilcoxon signed-rank), two-sided
  double p_holm = 1.0;        ///< Holm-adjusted over the family (set by holm_family)
  double spread = 0.0;        ///< pooled sample SD (paired: SD of the differences)
  double mdd = 0.0;           ///< minimum detectable difference (80% power, 5%) at these seeds
  double seeds_needed = 0.0;  ///< per configuration to detect the observed difference
  /// Rank-only: seeds per configuration a rank test at `alpha` needs to detect the observed
  /// P(A better) with 80% power (seeds_for_probability, Noether); NaN otherwise.
  double rank_seeds_needed = std::numeric_limits<double>::quiet_NaN();
  bool constant = false;        ///< every value of both is the same number: nothing to test
  double constant_value = 0.0;  ///< that number
  /// A value is a failure (+-inf, the worst outcome) or censored: compared by rank only (no
  /// IQM difference, no pairing, no power figures: means of such values do not exist).
  bool rank_only = false;
  std::size_t reached_a = 0, reached_b = 0;  ///< finite values (measured, or events)
  /// "Time to" figures: the common horizon, the smaller of the two budgets on the figure's
  /// axis; both sides are censored there (NaN for other figures).
  double horizon = std::numeric_limits<double>::quiet_NaN();
  /// "Time to" figures: no run of either side got there before the common horizon, so there
  /// is no evidence either way.
  bool no_events = false;
  std::string test;         ///< "wilcoxon_signed_rank", "mann_whitney_u" or "gehan"
  double difference = 0.0;  ///< the observed difference the power figures are about
  double alpha = 0.05;      ///< the level the power figures are computed at (set_power)
};

/// The factor in which two configurations differ, when they are described by the same factors
/// and differ in exactly one; "" otherwise (none, several, or different sets of factors).
std::string single_difference(const std::map<std::string, std::string>& a,
                              const std::map<std::string, std::string>& b);

/// Every pair of `configs` differing in one factor alone, compared on their values (a before b
/// in the order given). `lower_is_better` orients the probability of improvement. p_holm is
/// p_value until holm_family runs. `allow_pairing` false keeps every comparison unpaired (for a
/// censored figure, whose placeholders make differences meaningless).
std::vector<FactorComparison> compare_by_factor(const std::vector<ConfigSample>& configs,
                                                bool lower_is_better,
                                                const BootstrapOptions& options = {},
                                                bool allow_pairing = true);

/// The per-seed differences a - b when `a` and `b` ran exactly the same distinct seeds (in any
/// order), else an empty vector.
std::vector<double> paired_differences(const ConfigSample& a, const ConfigSample& b);

/// Holm-adjusts the p-values of one family of comparisons, in place, and computes every
/// member's power figures at the level Holm applies to the family's smallest p-value,
/// alpha / m (set_power): the level a difference has to reach to be declared at all.
void holm_family(std::vector<FactorComparison*>& family, double alpha = 0.05);

/// The minimum detectable difference (80% power) and the seeds needed to detect the observed
/// difference, for a two-sided test at `alpha`, from the comparison's spread and seeds. NaN
/// for a rank-only comparison.
void set_power(FactorComparison& c, double alpha);

}  // namespace pitch::stats
