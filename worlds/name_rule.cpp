// pitch::worlds name rule: the rule of name_rule.h.
#include "worlds/name_rule.h"

namespace pitch::worlds {

std::string name_problem(std::string_view name) {
  if (name.empty()) return "it is empty";
  if (name.size() > kMaxNameBytes) return "longer than " + std::to_string(kMaxNameBytes) + " bytes";
  if (name.front() == '.') return "it starts with a dot";
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-' || c == '+';
    if (ok) continue;
    if (c == '/' || c == '\\') return "it holds a path separator";
    if (c < 0x20 || c == 0x7f) return "it holds a control character";
    return "it holds '" + shown_name(std::string_view(&ch, 1)) +
           "': a name has only letters, digits, '.', '_', '-' or '+'";
  }
  return "";
}

std::string shown_name(std::string_view name) {
  std::string shown;
  for (const char ch : name.substr(0, 64)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c < 0x7f) {
      shown += ch;
    } else {
      static const char* kHex = "0123456789abcdef";
      shown += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
    }
  }
  return shown;
}

}  // namespace pitch::worlds
