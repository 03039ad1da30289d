#include "tools/stats/comparisons.h"

#include <algorithm>
#include <cmath>

#include "learning/rng.h"
#include "learning/table_file.h"
#include "tools/stats/stats.h"

namespace pitch::report {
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

}  // namespace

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
      const std::vector<double> d =
          allow_pairing ? paired_differences(a, b) : std::vector<double>{};
      if (!d.empty()) {
        c.paired = true;
        c.pairs = d.size();
        c.mean_difference = bootstrap(
            d, [](std::span<const double> x) { return mean(x); }, o);
        c.p_value = c.constant ? 1.0 : wilcoxon_signed_rank(d).p_value;
        c.spread = d.size() > 1 ? sd(d) : 0.0;
        c.mdd = minimum_detectable_difference(c.spread, static_cast<double>(d.size()), true);
        c.seeds_needed = seeds_for_difference(mean(d), c.spread, true);
      } else {
        c.p_value = c.constant ? 1.0 : mann_whitney_u(a.x, b.x).p_value;
        c.spread = pooled_sd(a.x, b.x);
        const double n = static_cast<double>(std::min(c.n_a, c.n_b));
        c.mdd = minimum_detectable_difference(c.spread, n);
        c.seeds_needed = seeds_for_difference(mean(a.x) - mean(b.x), c.spread);
      }
      c.p_holm = c.p_value;
      out.push_back(std::move(c));
    }
  return out;
}

void holm_family(std::vector<FactorComparison*>& family) {
  std::vector<double> p;
  for (const FactorComparison* c : family) p.push_back(c->p_value);
  const std::vector<double> adjusted = holm_adjust(p);
  for (std::size_t i = 0; i < family.size(); ++i) family[i]->p_holm = adjusted[i];
}

}  // namespace pitch::report
