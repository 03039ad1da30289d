#include "tools/stats/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

namespace pitch::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double variance(std::span<const double> x) {
  const double m = mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return s / static_cast<double>(x.size() - 1);
}

}  // namespace

double mean(std::span<const double> x) {
  if (x.empty()) return kNaN;
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sd(std::span<const double> x) {
  return x.size() < 2 ? kNaN : std::sqrt(variance(x));
}

double median(std::span<const double> x) {
  if (x.empty()) return kNaN;
  std::vector<double> v(x.begin(), x.end());
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double iqm(std::span<const double> x) {
  if (x.empty()) return kNaN;
  std::vector<double> v(x.begin(), x.end());
  std::sort(v.begin(), v.end());
  const std::size_t cut = v.size() / 4;
  return mean(std::span<const double>(v).subspan(cut, v.size() - 2 * cut));
}

std::vector<double> holm_adjust(std::span<const double> p_values) {
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - j) * p_values[order[j]]));
    adjusted[order[j]] = running;
  }
  return adjusted;
}

namespace {
double power_factor(double alpha, double power) {
  const boost::math::normal z;
  return boost::math::quantile(z, 1.0 - alpha / 2.0) + boost::math::quantile(z, power);
}
}  // namespace

double minimum_detectable_difference(double sd, double n, bool paired, double alpha, double power) {
  if (!(n >= 1.0)) return std::numeric_limits<double>::infinity();
  return power_factor(alpha, power) * sd * std::sqrt((paired ? 1.0 : 2.0) / n);
}

double seeds_for_difference(double difference, double sd, bool paired, double alpha, double power) {
  if (!(std::fabs(difference) > 0.0)) return std::numeric_limits<double>::infinity();
  const double r = power_factor(alpha, power) * sd / std::fabs(difference);
  return std::max(2.0, std::ceil((paired ? 1.0 : 2.0) * r * r));
}

double seeds_for_probability(double p_better, double alpha, double power) {
  const double d = p_better - 0.5;
  if (!(std::fabs(d) > 0.0)) return std::numeric_limits<double>::infinity();
  const double z = power_factor(alpha, power);
  return std::max(2.0, std::ceil(z * z / (6.0 * d * d)));
}

std::vector<double> performance_profile(std::span<const double> x,
                                        std::span<const double> thresholds, bool lower_is_better) {
  std::vector<double> out;
  for (double tau : thresholds) {
    std::size_t k = 0;
    for (double v : x) k += lower_is_better ? v <= tau : v > tau;
    out.push_back(x.empty() ? kNaN : static_cast<double>(k) / static_cast<double>(x.size()));
  }
  return out;
}

double t_critical(double df, double level) {
  boost::math::students_t dist(df);
  return boost::math::quantile(dist, 0.5 + level / 2.0);
}

Interval mean_ci(std::span<const double> x, double level) {
  const double m = mean(x);
  if (x.size() < 2) return {m, m};
  const double half =
      t_critical(static_cast<double>(x.size() - 1), level) * sd(x) / std::sqrt(double(x.size()));
  return {m - half, m + half};
}

TestResult welch_t_test(std::span<const double> a, std::span<const double> b) {
  TestResult r;
  if (a.size() < 2 || b.size() < 2) return r;
  const double va = variance(a) / static_cast<double>(a.size());
  const double vb = variance(b) / static_cast<double>(b.size());
  const double diff = mean(a) - mean(b);
  if (va + vb == 0.0) {
    r.statistic = diff == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
    r.p_value = diff == 0.0 ? 1.0 : 0.0;
    return r;
  }
  r.statistic = diff / std::sqrt(va + vb);
  r.df =
      (va + vb) * (va + vb) /
      (va * va / static_cast<double>(a.size() - 1) + vb * vb / static_cast<double>(b.size() - 1));
  boost::math::students_t dist(r.df);
  r.p_value = 2.0 * boost::math::cdf(boost::math::complement(dist, std::fabs(r.statistic)));
  return r;
}

TestResult mann_whitney_u(std::span<const double> a, std::span<const double> b) {
  TestResult r;
  const double na = static_cast<double>(a.size());
  const double nb = static_cast<double>(b.size());
  if (a.empty() || b.empty()) return r;
  // Midranks of the pooled sample and the tie term sum(t^3 - t).
  std::vector<std::pair<double, int>> pooled;
  for (double v : a) pooled.push_back({v, 0});
  for (double v : b) pooled.push_back({v, 1});
  std::sort(pooled.begin(), pooled.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  double rank_sum_a = 0.0;
  double ties = 0.0;
  for (std::size_t i = 0; i < pooled.size();) {
    std::size_t j = i;
    while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
    const double t = static_cast<double>(j - i);
    const double midrank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2.0;
    for (std::size_t k = i; k < j; ++k)
      if (pooled[k].second == 0) rank_sum_a += midrank;
    ties += t * t * t - t;
    i = j;
  }
  r.statistic = rank_sum_a - na * (na + 1.0) / 2.0;
  const double n = na + nb;
  const double mu = na * nb / 2.0;
  const double var = na * nb / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
  if (var <= 0.0) return r;  // every value tied: no evidence either way
  const double d = r.statistic - mu;
  const double corrected = std::fabs(d) > 0.5 ? std::fabs(d) - 0.5 : 0.0;
  r.z = std::copysign(corrected / std::sqrt(var), d);
  boost::math::normal normal;
  r.p_value =
      std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(normal, std::fabs(r.z))));
  return r;
}

TestResult wilcoxon_signed_rank(std::span<const double> d) {
  TestResult r;
  // Zero differences are dropped (Wilcoxon's convention, as R's wilcox.test).
  std::vector<double> x;
  for (double v : d)
    if (v != 0.0) x.push_back(v);
  const std::size_t n = x.size();
  if (n == 0) return r;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return std::fabs(x[i]) < std::fabs(x[j]); });
  // Doubled midranks are integers, so the exact distribution is a count over integer sums.
  std::vector<int> rank2(n);
  double ties = 0.0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && std::fabs(x[order[j]]) == std::fabs(x[order[i]])) ++j;
    const double t = static_cast<double>(j - i);
    for (std::size_t k = i; k < j; ++k) rank2[order[k]] = static_cast<int>(i + 1 + j);
    ties += t * t * t - t;
    i = j;
  }
  long v2 = 0, total2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total2 += rank2[i];
    if (x[i] > 0) v2 += rank2[i];
  }
  r.statistic = static_cast<double>(v2) / 2.0;
  const double nn = static_cast<double>(n);
  const double mu = nn * (nn + 1.0) / 4.0;
  const double var = nn * (nn + 1.0) * (2.0 * nn + 1.0) / 24.0 - ties / 48.0;
  const double dev = r.statistic - mu;
  r.z = var > 0.0 ? dev / std::sqrt(var) : 0.0;
  if (n <= kExactSignedRankLimit) {
    // Every sign pattern is equally likely under H0: count the sums of the positive ranks.
    std::vector<double> count(static_cast<std::size_t>(total2) + 1, 0.0);
    count[0] = 1.0;
    long reach = 0;
    for (std::size_t i = 0; i < n; ++i) {
      reach += rank2[i];
      for (long s = reach; s >= rank2[i]; --s) count[s] += count[s - rank2[i]];
    }
    double below = 0.0, above = 0.0, all = 0.0;
    for (long s = 0; s <= total2; ++s) {
      all += count[s];
      if (s <= v2) below += count[s];
      if (s >= v2) above += count[s];
    }
    r.p_value = std::min(1.0, 2.0 * std::min(below, above) / all);
    return r;
  }
  if (var <= 0.0) return r;
  const double corrected = std::fabs(dev) > 0.5 ? std::fabs(dev) - 0.5 : 0.0;
  boost::math::normal normal;
  r.p_value = std::min(
      1.0, 2.0 * boost::math::cdf(boost::math::complement(normal, corrected / std::sqrt(var))));
  return r;
}

double cohens_d(std::span<const double> a, std::span<const double> b) {
  if (a.size() < 2 || b.size() < 2) return kNaN;
  const double na = static_cast<double>(a.size());
  const double nb = static_cast<double>(b.size());
  const double pooled =
      std::sqrt(((na - 1.0) * variance(a) + (nb - 1.0) * variance(b)) / (na + nb - 2.0));
  const double diff = mean(a) - mean(b);
  if (pooled == 0.0)
    return diff == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), diff);
  return diff / pooled;
}

double rank_biserial(std::span<const double> a, std::span<const double> b) {
  if (a.empty() || b.empty()) return kNaN;
  const double u = mann_whitney_u(a, b).statistic;
  return 2.0 * u / (static_cast<double>(a.size()) * static_cast<double>(b.size())) - 1.0;
}

const char* effect_size_word(double d) {
  const double m = std::fabs(d);
  if (!(m >= 0.2)) return "negligible";
  if (m < 0.5) return "small";
  if (m < 0.8) return "medium";
  return "large";
}

}  // namespace pitch::stats
