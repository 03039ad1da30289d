// Runs the pitch binary in a shell for CLI tests and captures exit code, stdout and stderr.
#pragma once

#include <filesystem>
#include <string>

namespace pitch::testing {

/// What one command did.
struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `pitch ARGS` (ARGS as shell words) from `cwd`.
CommandResult run_pitch(const std::string& args, const std::filesystem::path& cwd = ".");

/// A fresh empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The whole content of a file ("" when missing).
std::string slurp(const std::filesystem::path& path);

}  // namespace pitch::testing
