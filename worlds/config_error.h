// pitch::worlds configuration errors: every bad input names its file, line, column and key path.
#pragma once

#include <stdexcept>
#include <string>

namespace pitch::worlds {

/// Where a value came from: a file (or "--set"), 1-based line and column (0 when unknown).
struct Mark {
  std::string file;
  int line = 0;
  int column = 0;
};

/// A bad world file, override or value. what() is one line: `FILE:LINE:COL: key.path: message`.
class ConfigError : public std::runtime_error {
 public:
  /// An error at `mark` for the key `path` (may be empty for file-level errors).
  ConfigError(const Mark& mark, const std::string& path, const std::string& message);

  const Mark& mark() const { return mark_; }
  const std::string& path() const { return path_; }
  const std::string& message() const { return message_; }

 private:
  Mark mark_;
  std::string path_;
  std::string message_;
};

}  // namespace pitch::worlds
