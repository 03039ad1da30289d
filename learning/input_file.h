// pitch::learning input files: the one reader-side rule for every file pitch reads (weights,
// tables, checkpoints, trajectories, snapshots, visit counts, summaries, goldens). The file is
// opened without blocking (a FIFO never hangs the open), refused unless it is a regular file
// (a device, FIFO, socket or directory, also behind a symlink, would never end or cannot be
// read), and its size is checked against the caller's bound before a byte is allocated.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace pitch::learning {

/// An input file refused by the rule or unreadable: what() is "<path>: <reason>".
class InputFileError : public std::runtime_error {
 public:
  /// What is wrong (`reason`) with file `path`.
  InputFileError(const std::string& path, const std::string& reason);
  /// The file concerned.
  const std::string& path() const { return path_; }
  /// The reason alone, e.g. "not a regular file (a FIFO)".
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

/// Why `path` cannot be read by the rule ("" when it can), without opening it: absent, a
/// directory, a device, FIFO or socket (symlinks followed), or larger than `max_bytes`.
std::string input_file_problem(const std::filesystem::path& path, std::uint64_t max_bytes);

/// Reads the whole of `path` by the rule: InputFileError naming the path when it is absent,
/// not a regular file, larger than `max_bytes` (checked on the open file before reading) or
/// unreadable.
std::string read_input_file(const std::filesystem::path& path, std::uint64_t max_bytes);

}  // namespace pitch::learning
