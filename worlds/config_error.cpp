#include "worlds/config_error.h"

namespace pitch::worlds {
namespace {

std::string format(const Mark& mark, const std::string& path, const std::string& message) {
  std::string out;
  out.reserve(mark.file.size() + path.size() + message.size() + 32);
  out.append(mark.file.empty() ? "<input>" : mark.file);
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
