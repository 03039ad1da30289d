#include "tools/stats/survival.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/normal.hpp>

namespace pitch::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The first time a curve (one value per step) falls to `p` or below, with R's midpoint rule
/// when it sits exactly at p; +inf when it never does.
template <typename Value>
double first_at_or_below(const std::vector<SurvivalStep>& steps, double p, Value value) {
  constexpr double kTol = 1e-12;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double v = value(steps[i]);
    if (std::fabs(v - p) < kTol) {
      return i + 1 < steps.size() ? 0.5 * (steps[i].time + steps[i + 1].time) : steps[i].time;
    }
    if (v < p) return steps[i].time;
  }
  return kInf;
}

}  // namespace

KaplanMeier kaplan_meier(std::span<const TimeToEvent> data, double level) {
  KaplanMeier km;
  km.n = static_cast<int>(data.size());
  if (data.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    km.median = nan;
    km.median_ci = {nan, nan};
    return km;
  }
  std::vector<TimeToEvent> sorted(data.begin(), data.end());
  std::sort(sorted.begin(), sorted.end(),
            [](const TimeToEvent& a, const TimeToEvent& b) { return a.time < b.time; });
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + level / 2.0);
  double survival = 1.0, greenwood = 0.0;
  int at_risk = km.n;
  for (std::size_t i = 0; i < sorted.size();) {
    const double t = sorted[i].time;
    int events = 0, leaving = 0;
    for (; i < sorted.size() && sorted[i].time == t; ++i, ++leaving) events += sorted[i].event;
    if (events > 0) {
      km.events += events;
      survival *= 1.0 - static_cast<double>(events) / at_risk;
      SurvivalStep step{t, at_risk, events, survival, {0.0, 1.0}};
      if (events < at_risk) {
        greenwood +=
            static_cast<double>(events) / (static_cast<double>(at_risk) * (at_risk - events));
        const double se = std::sqrt(greenwood);
        step.band = {std::clamp(survival * std::exp(-z * se), 0.0, 1.0),
                     std::clamp(survival * std::exp(z * se), 0.0, 1.0)};
      }  // S = 0: Greenwood's variance is undefined (survfit: NA); the band is all of [0, 1].
      km.steps.push_back(step);
    }
    at_risk -= leaving;
  }
  km.median = first_at_or_below(km.steps, 0.5, [](const SurvivalStep& s) { return s.survival; });
  km.median_ci = {
      first_at_or_below(km.steps, 0.5, [](const SurvivalStep& s) { return s.band.lo; }),
      first_at_or_below(km.steps, 0.5, [](const SurvivalStep& s) { return s.band.hi; })};
  return km;
}

SurvivalTest gehan_test(std::span<const TimeToEvent> a, std::span<const TimeToEvent> b) {
  SurvivalTest out;
  std::vector<TimeToEvent> all(a.begin(), a.end());
  all.insert(all.end(), b.begin(), b.end());
  const auto before = [](const TimeToEvent& x, const TimeToEvent& y) {
    return x.event && (x.time < y.time || (x.time == y.time && !y.event));
  };
  std::vector<double> score(all.size(), 0.0);
  for (std::size_t i = 0; i < all.size(); ++i) {
    out.events += all[i].event;
    for (std::size_t j = 0; j < all.size(); ++j) {
      if (before(all[j], all[i])) score[i] += 1.0;
      if (before(all[i], all[j])) score[i] -= 1.0;
    }
  }
  if (a.empty() || b.empty()) return out;
  double w = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (i < a.size()) w += score[i];
    squares += score[i] * score[i];
  }
  const auto na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double n = na + nb;
  const double variance = na * nb / (n * (n - 1.0)) * squares;
  out.statistic = w;
  if (out.events == 0 || !(variance > 0.0)) return out;
  out.z = w / std::sqrt(variance);
  out.p_value = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(boost::math::normal(),
                                                                             std::fabs(out.z))));
  return out;
}

}  // namespace pitch::stats
