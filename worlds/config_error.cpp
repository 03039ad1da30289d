#include "worlds/config_error.h"

namespace pitch::worlds {
namespace {

/// At most `n` bytes of `s` (a hostile key or value must not make a message megabytes long).
std::string cut(const std::string& s, std::size_t n) {
  return s.size() <= n ? s : s.substr(0, n - 3) + "...";
}

std::string format(const Mark& mark, const std::string& raw_path, const std::string& raw_message) {
  const std::string path = cut(raw_path, 200);
  const std::string message = cut(raw_message, 1000);
  std::string out;
  out.reserve(mark.file.size() + path.size() + message.size() + 32);
  out.append(mark.file.empty() ? "<input>" : cut(mark.file, 1000));
  if (mark.line > 0) {
    out.append(":").append(std::to_string(mark.line));
    out.append(":").append(std::to_string(mark.column));
  }
  out.append(": ");
  if (!path.empty()) out.append(path).append(": ");
  out.append(message);
  return out;
}

}  // namespace

ConfigError::ConfigError(const Mark& mark, const std::string& path, const std::string& message)
    : std::runtime_error(format(mark, path, message)),
      mark_(mark),
      path_(path),
      message_(message) {}

}  // namespace pitch::worlds
