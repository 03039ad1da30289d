// pitch::render axis ticks.
#include "render/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pitch::render {

double nice_step(double range, int target) {
  target = std::max(target, 1);
  const double raw = range / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
  return nice * mag;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(std::isfinite(lo) && std::isfinite(hi))) return {};
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) return {lo};
  const double step = nice_step(hi - lo, target);
  const double eps = 1e-9;
  std::vector<double> ticks;
  const auto first = static_cast<long long>(std::ceil(lo / step - eps));
  const auto last = static_cast<long long>(std::floor(hi / step + eps));
  for (long long k = first; k <= last; ++k) {
    const double t = static_cast<double>(k) * step;
    ticks.push_back(t == 0.0 ? 0.0 : t);  // no "-0"
  }
  return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
  if (!(lo > 0.0) || !std::isfinite(hi)) return {};
  if (hi < lo) std::swap(lo, hi);
  const double eps = 1e-9;
  const int k0 = static_cast<int>(std::ceil(std::log10(lo) - eps));
  const int k1 = static_cast<int>(std::floor(std::log10(hi) + eps));
  std::vector<double> ticks;
  for (int k = k0; k <= k1; ++k) ticks.push_back(std::pow(10.0, k));
  if (ticks.size() >= 3) return ticks;
  ticks.clear();
  for (int k = k0 - 1; k <= k1; ++k) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double t = m * std::pow(10.0, k);
      if (t >= lo * (1 - eps) && t <= hi * (1 + eps)) ticks.push_back(t);
    }
  }
  if (ticks.size() >= 2) return ticks;
  return nice_ticks(lo, hi, 4);
}

std::string format_tick(double value, double step) {
  if (value == 0.0 || std::abs(value) < std::abs(step) * 1e-9) return "0";
  char buf[64];
  const double a = std::abs(value);
  if (a >= 1e6 || a < 1e-4) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
    // Tidy "2e+06" into "2e6" and "1e-05" into "1e-5".
    std::string s = buf;
    const auto e = s.find('e');
    if (e == std::string::npos) return s;
    std::string mant = s.substr(0, e), exp = s.substr(e + 1);
    const bool neg = !exp.empty() && exp[0] == '-';
    if (!exp.empty() && (exp[0] == '+' || exp[0] == '-')) exp.erase(0, 1);
    exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
    return mant + "e" + (neg ? "-" : "") + exp;
  }
  const int decimals =
      std::clamp(static_cast<int>(-std::floor(std::log10(std::abs(step)) + 1e-9)), 0, 10);
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace pitch::render
