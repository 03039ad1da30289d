// pitch::learning number formatting: exact (error messages, descriptions) and for people.
#pragma once

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace pitch::learning {

/// A double as text with enough digits to read back (17 significant digits, trailing zeros off).
inline std::string format_value(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

/// A figure as a person reads it: whole numbers as they are, others to `significant`
/// significant digits (4 by default) without trailing zeros or an exponent ("-254.6", "0.0125",
/// "35", "12346"); an exponent only below 1e-4 or from 1e15 on. The one formatter of every
/// number the command line prints for people (files keep format_value's round trip).
inline std::string format_figure(double v, int significant = 4) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  const double a = std::fabs(v);
  std::ostringstream os;
  if (a != 0 && (a < 1e-4 || a >= 1e15)) {
    os.precision(significant);
    os << v;
    return os.str();
  }
  if (v == std::trunc(v)) {
    os << static_cast<long long>(v);
    return os.str();
  }
  const int magnitude = static_cast<int>(std::floor(std::log10(a)));
  const int decimals = std::max(0, significant - 1 - magnitude);
  os << std::fixed;
  os.precision(decimals);
  os << v;
  std::string t = os.str();
  if (t.find('.') != std::string::npos) {
    while (t.back() == '0') t.pop_back();
    if (t.back() == '.') t.pop_back();
  }
  return t == "-0" ? "0" : t;
}

}  // namespace pitch::learning
