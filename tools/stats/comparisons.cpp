#include "tools/stats/comparisons.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "learning/rng.h"
#include "learning/table_file.h"
#include "tools/stats/stats.h"
#include "tools/stats/survival.h"

namespace pitch::stats {
namespace {

bool all_equal(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty()) return true;
  const double v = a.front();
  const auto same = [v](double x) { return x == v; };
  return std::all_of(a.begin(), a.end(), same) && std::all_of(b.begin(), b.end(), same);
}

double pooled_sd(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() + b.size() < 3) return 0.0;
  const double va = a.size() > 1 ? std::pow(sd(a), 2) * static_cast<double>(a.size() - 1) : 0.0;
  const double vb = b.size() > 1 ? std::pow(sd(b), 2) * static_cast<double>(b.size() - 1) : 0.0;
  return std::sqrt((va + vb) / static_cast<double>(a.size() + b.size() - 2));
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A "time to" comparison: both sides censored at the smaller of their budgets, then Gehan's
/// test and the probability of improvement with censored runs tied last.
void time_to_comparison(const ConfigSample& a, const ConfigSample& b, bool lower_is_better,
                        const BootstrapOptions& o, FactorComparison& c) {
  double h = std::numeric_limits<double>::infinity();
  for (const auto* s : {&a, &b})
    for (double v : s->horizon)
      if (!std::isnan(v)) h = std::min(h, v);
  c.horizon = h;
  c.rank_only = true;
  c.test = "gehan";
  const auto censor = [h](const ConfigSample& s, std::vector<double>& ranked,
                          std::vector<TimeToEvent>& data, std::size_t& reached) {
    for (double v : s.x) {
      const bool event = std::isfinite(v) && v <= h;
      ranked.push_back(event ? v : std::numeric_limits<double>::infinity());
      data.push_back({event ? v : h, event});
      reached += event;
    }
  };
  std::vector<double> xa, xb;
  std::vector<TimeToEvent> ta, tb;
  censor(a, xa, ta, c.reached_a);
  censor(b, xb, tb, c.reached_b);
  c.no_events = c.reached_a + c.reached_b == 0;
  c.constant = all_equal(xa, xb);
  c.constant_value = xa.front();
  c.improvement = c.no_events ? Estimate{0.5, {0.5, 0.5}}
                              : probability_of_improvement_ci(xa, xb, lower_is_better, o);
  c.iqm_difference = {kNaN, {kNaN, kNaN}};
  c.p_value = c.no_events ? 1.0 : gehan_test(ta, tb).p_value;
  c.spread = kNaN;
  c.difference = kNaN;
  set_power(c, c.alpha);
}

}  // namespace

void set_power(FactorComparison& c, double alpha) {
  c.alpha = alpha;
  c.rank_seeds_needed = c.rank_only && !c.no_events && !c.constant
                            ? seeds_for_probability(c.improvement.value, alpha)
                            : kNaN;
  if (c.rank_only || std::isnan(c.spread)) {
    c.mdd = kNaN;
    c.seeds_needed = kNaN;
    return;
  }
  const double n =
      c.paired ? static_cast<double>(c.pairs) : static_cast<double>(std::min(c.n_a, c.n_b));
  c.mdd = minimum_detectable_difference(c.spread, n, c.paired, alpha);
  c.seeds_needed = seeds_for_difference(c.difference, c.spread, c.paired, alpha);
}

std::vector<double> paired_differences(const ConfigSample& a, const ConfigSample& b) {
  if (a.seeds.size() != a.x.size() || b.seeds.size() != b.x.size() || a.x.size() != b.x.size() ||
      a.x.empty())
    return {};
  std::map<std::uint64_t, double> by_seed;
  for (std::size_t i = 0; i < b.x.size(); ++i)
    if (!by_seed.emplace(b.seeds[i], b.x[i]).second) return {};  // a seed twice: not a pairing
  std::vector<double> d;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    const auto it = by_seed.find(a.seeds[i]);
    if (it == by_seed.end()) return {};
    d.push_back(a.x[i] - it->second);
    by_seed.erase(it);  // a seed twice in a is caught here
  }
  return d;
}

std::string single_difference(const std::map<std::string, std::string>& a,
                              const std::map<std::string, std::string>& b) {
  // Two configurations described by different factors (from two sweeps, say) differ in what
  // those factors leave unsaid: never a single-factor difference.
  if (a.size() != b.size()) return "";
  std::string diff;
  int n = 0;
  for (const auto& [k, v] : a) {
    const auto it = b.find(k);
    if (it == b.end()) return "";
    if (it->second != v) {
      diff = k;
      ++n;
    }
  }
  return n == 1 ? diff : "";
}

std::vector<FactorComparison> compare_by_factor(const std::vector<ConfigSample>& configs,
                                                bool lower_is_better,
                                                const BootstrapOptions& options,
                                                bool allow_pairing) {
  std::vector<FactorComparison> out;
  for (std::size_t i = 0; i < configs.size(); ++i)
    for (std::size_t j = i + 1; j < configs.size(); ++j) {
      const ConfigSample& a = configs[i];
      const ConfigSample& b = configs[j];
      const std::string factor = single_difference(a.values, b.values);
      if (factor.empty() || a.x.empty() || b.x.empty()) continue;
      FactorComparison c;
      c.factor = factor;
      c.level_a = a.values.count(factor) ? a.values.at(factor) : "";
      c.level_b = b.values.count(factor) ? b.values.at(factor) : "";
      for (const auto& [k, v] : a.values)
        if (k != factor) c.fixed[k] = v;
      c.label_a = a.label;
      c.label_b = b.label;
      c.n_a = a.x.size();
      c.n_b = b.x.size();
      c.constant = all_equal(a.x, b.x);
      c.constant_value = a.x.front();
      // Each comparison draws from its own stream of the report's seed, named by what it
      // compares, so adding a configuration does not move the intervals of the others.
      BootstrapOptions o = options;
      const std::string name = factor + "\n" + a.label + "\n" + b.label;
      o.seed = learning::derive_seed(options.seed, learning::fnv1a64(name.data(), name.size()));
      c.improvement = probability_of_improvement_ci(a.x, b.x, lower_is_better, o);
      c.iqm_difference = bootstrap_two_sample(
          a.x, b.x,
          [](std::span<const double> x, std::span<const double> y) { return iqm(x) - iqm(y); }, o);
      if (!a.horizon.empty() || !b.horizon.empty()) {
        time_to_comparison(a, b, lower_is_better, o, c);
        c.p_holm = c.p_value;
        out.push_back(std::move(c));
        continue;
      }
      const auto finite = [](const std::vector<double>& x) {
        return static_cast<std::size_t>(
            std::count_if(x.begin(), x.end(), [](double v) { return std::isfinite(v); }));
      };
      c.reached_a = finite(a.x);
      c.reached_b = finite(b.x);
      c.rank_only = c.reached_a < a.x.size() || c.reached_b < b.x.size();
      if (c.rank_only) c.iqm_difference = {kNaN, {kNaN, kNaN}};
      const std::vector<double> d =
          allow_pairing && !c.rank_only ? paired_differences(a, b) : std::vector<double>{};
      if (!d.empty()) {
        c.paired = true;
        c.pairs = d.size();
        c.mean_difference = bootstrap(
            d, [](std::span<const double> x) { return mean(x); }, o);
        c.p_value = c.constant ? 1.0 : wilcoxon_signed_rank(d).p_value;
        c.spread = d.size() > 1 ? sd(d) : 0.0;
        c.difference = mean(d);
        c.test = "wilcoxon_signed_rank";
      } else {
        c.p_value = c.constant ? 1.0 : mann_whitney_u(a.x, b.x).p_value;
        c.spread = c.rank_only ? kNaN : pooled_sd(a.x, b.x);
        c.difference = c.rank_only ? kNaN : mean(a.x) - mean(b.x);
        c.test = "mann_whitney_u";
      }
      set_power(c, c.alpha);
      c.p_holm = c.p_value;
      out.push_back(std::move(c));
    }
  return out;
}

void holm_family(std::vector<FactorComparison*>& family, double alpha) {
  std::vector<double> p;
  for (const FactorComparison* c : family) p.push_back(c->p_value);
  const std::vector<double> adjusted = holm_adjust(p);
  const double applied = family.empty() ? alpha : alpha / static_cast<double>(family.size());
  for (std::size_t i = 0; i < family.size(); ++i) {
    family[i]->p_holm = adjusted[i];
    set_power(*family[i], applied);
  }
}

}  // namespace pitch::stats
