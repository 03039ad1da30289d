// pitch::learning number formatting for error messages and descriptions.
#pragma once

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

}  // namespace pitch::learning
