// pitch::report HTML escaping: the rules of html.h.
#include "tools/report/html.h"

namespace pitch::report {
namespace {

/// The character reference of one of the five characters HTML gives meaning, or null.
const char* reference(char c) {
  switch (c) {
    case '&':
      return "&amp;";
    case '<':
      return "&lt;";
    case '>':
      return "&gt;";
    case '"':
      return "&quot;";
    case '\'':
      return "&#39;";
    case '\0':
      return "\xef\xbf\xbd";  // U+FFFD: a NUL is a parse error in HTML
    default:
      return nullptr;
  }
}

std::string escaped(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (const char c : s) {
    if (const char* r = reference(c))
      o += r;
    else
      o += c;
  }
  return o;
}

}  // namespace

std::string html_text(std::string_view text) {
  return escaped(text);
}

std::string html_attribute(std::string_view value) {
  return escaped(value);
}

std::string json_for_script(const nlohmann::json& j) {
  // Invalid UTF-8 in a string becomes U+FFFD rather than an exception: a page is still written.
  const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string o;
  o.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    // '<', '>' and '&' occur in JSON only inside strings, where \u escapes mean the same.
    if (c == '<') {
      o += "\\u003c";
    } else if (c == '>') {
      o += "\\u003e";
    } else if (c == '&') {
      o += "\\u0026";
    } else if (c == '\xe2' && i + 2 < text.size() && text[i + 1] == '\x80' &&
               (text[i + 2] == '\xa8' || text[i + 2] == '\xa9')) {
      o += text[i + 2] == '\xa8' ? "\\u2028" : "\\u2029";  // line separators of old JS parsers
      i += 2;
    } else {
      o += c;
    }
  }
  return o;
}

}  // namespace pitch::report
