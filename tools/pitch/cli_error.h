// pitch CLI errors and exit codes: 0 ok, 1 runtime failure, 2 usage or configuration error.
#pragma once

#include <stdexcept>
#include <string>

namespace pitch::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitUsage = 2;

/// Bad command-line use or bad input files: printed as one line, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pitch::cli
