#include "tools/stats/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/normal.hpp>

#include "learning/rng.h"

namespace pitch::stats {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double normal_cdf(double z) {
  return boost::math::cdf(boost::math::normal(), z);
}
double normal_quantile(double p) {
  return boost::math::quantile(boost::math::normal(), p);
}

/// The jackknife acceleration sum(d^3) / (6 sum(d^2)^1.5), d = mean - leave-one-out values;
/// 0 when every leave-one-out value is the same.
double acceleration(std::span<const double> jackknife) {
  if (jackknife.size() < 2) return 0.0;
  double m = 0.0;
  for (double v : jackknife) m += v;
  m /= static_cast<double>(jackknife.size());
  double s2 = 0.0, s3 = 0.0;
  for (double v : jackknife) {
    const double d = m - v;
    s2 += d * d;
    s3 += d * d * d;
  }
  return s2 > 0.0 ? s3 / (6.0 * std::pow(s2, 1.5)) : 0.0;
}

/// The interval of `replicates` around `value` (jackknife values only for BCa).
Interval interval_of(std::vector<double> replicates, double value,
                     std::span<const double> jackknife, const BootstrapOptions& options) {
  std::sort(replicates.begin(), replicates.end());
  const double tail = (1.0 - options.level) / 2.0;
  double q_lo = tail, q_hi = 1.0 - tail;
  if (options.method == BootstrapMethod::kBCa && replicates.front() < replicates.back()) {
    const auto below = std::lower_bound(replicates.begin(), replicates.end(), value);
    const double b = static_cast<double>(replicates.size());
    // A value outside every replicate would make z0 infinite; keep it half a replicate in.
    const double share =
        std::clamp(static_cast<double>(below - replicates.begin()) / b, 0.5 / b, 1.0 - 0.5 / b);
    const double z0 = normal_quantile(share);
    const double a = acceleration(jackknife);
    const auto adjust = [&](double q) {
      const double z = z0 + normal_quantile(q);
      return normal_cdf(z0 + z / (1.0 - a * z));
    };
    q_lo = adjust(q_lo);
    q_hi = adjust(q_hi);
  }
  return {quantile_sorted(replicates, q_lo), quantile_sorted(replicates, q_hi)};
}

/// Appends one replicate of `stratum` (its size, drawn with replacement) to `out`.
void resample_into(std::span<const double> stratum, learning::Rng& rng, std::vector<double>& out) {
  for (std::size_t i = 0; i < stratum.size(); ++i)
    out.push_back(stratum[rng.below(static_cast<std::uint32_t>(stratum.size()))]);
}

}  // namespace

double quantile_sorted(std::span<const double> sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double h = (static_cast<double>(sorted.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

Estimate bootstrap(const std::vector<std::vector<double>>& strata, const Statistic& statistic,
                   const BootstrapOptions& options) {
  std::vector<std::vector<double>> used;
  std::vector<double> pooled;
  for (const auto& s : strata) {
    if (s.empty()) continue;
    used.push_back(s);
    pooled.insert(pooled.end(), s.begin(), s.end());
  }
  if (pooled.empty()) return {kNaN, {kNaN, kNaN}};
  const double value = statistic(pooled);
  learning::Rng rng(options.seed);
  std::vector<double> replicates;
  replicates.reserve(static_cast<std::size_t>(std::max(options.resamples, 1)));
  std::vector<double> draw;
  for (int r = 0; r < std::max(options.resamples, 1); ++r) {
    draw.clear();
    for (const auto& s : used) resample_into(s, rng, draw);
    replicates.push_back(statistic(draw));
  }
  std::vector<double> jackknife;
  if (options.method == BootstrapMethod::kBCa && pooled.size() > 1) {
    for (std::size_t i = 0; i < pooled.size(); ++i) {
      draw = pooled;
      draw.erase(draw.begin() + static_cast<std::ptrdiff_t>(i));
      jackknife.push_back(statistic(draw));
    }
  }
  return {value, interval_of(std::move(replicates), value, jackknife, options)};
}

Estimate bootstrap(std::span<const double> sample, const Statistic& statistic,
                   const BootstrapOptions& options) {
  std::vector<std::vector<double>> strata(1);
  strata[0].assign(sample.begin(), sample.end());
  return bootstrap(strata, statistic, options);
}

double probability_of_improvement(std::span<const double> x, std::span<const double> y,
                                  bool lower_is_better) {
  if (x.empty() || y.empty()) return kNaN;
  double wins = 0.0;
  for (double a : x)
    for (double b : y) wins += (lower_is_better ? a < b : a > b) ? 1.0 : a == b ? 0.5 : 0.0;
  return wins / (static_cast<double>(x.size()) * static_cast<double>(y.size()));
}

Estimate bootstrap_two_sample(std::span<const double> x, std::span<const double> y,
                              const TwoSampleStatistic& statistic,
                              const BootstrapOptions& options) {
  if (x.empty() || y.empty()) return {kNaN, {kNaN, kNaN}};
  const double value = statistic(x, y);
  learning::Rng rng(options.seed);
  std::vector<double> replicates, xs, ys;
  for (int r = 0; r < std::max(options.resamples, 1); ++r) {
    xs.clear();
    ys.clear();
    resample_into(x, rng, xs);
    resample_into(y, rng, ys);
    replicates.push_back(statistic(xs, ys));
  }
  std::vector<double> jackknife;
  if (options.method == BootstrapMethod::kBCa) {
    for (std::size_t i = 0; x.size() > 1 && i < x.size(); ++i) {
      xs.assign(x.begin(), x.end());
      xs.erase(xs.begin() + static_cast<std::ptrdiff_t>(i));
      jackknife.push_back(statistic(xs, y));
    }
    for (std::size_t i = 0; y.size() > 1 && i < y.size(); ++i) {
      ys.assign(y.begin(), y.end());
      ys.erase(ys.begin() + static_cast<std::ptrdiff_t>(i));
      jackknife.push_back(statistic(x, ys));
    }
  }
  return {value, interval_of(std::move(replicates), value, jackknife, options)};
}

Estimate probability_of_improvement_ci(std::span<const double> x, std::span<const double> y,
                                       bool lower_is_better, const BootstrapOptions& options) {
  return bootstrap_two_sample(
      x, y,
      [lower_is_better](std::span<const double> a, std::span<const double> b) {
        return probability_of_improvement(a, b, lower_is_better);
      },
      options);
}

ProfileEstimate performance_profile_ci(std::span<const double> x,
                                       std::span<const double> thresholds, bool lower_is_better,
                                       const BootstrapOptions& options) {
  ProfileEstimate out;
  for (double tau : thresholds) {
    const double t[] = {tau};
    const Estimate e = bootstrap(
        x,
        [&](std::span<const double> v) {
          return performance_profile(v, t, lower_is_better).front();
        },
        options);
    out.share.push_back(e.value);
    out.lower.push_back(e.ci.lo);
    out.upper.push_back(e.ci.hi);
  }
  return out;
}

}  // namespace pitch::stats
