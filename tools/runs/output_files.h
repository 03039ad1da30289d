// pitch CLI output files: run directories and atomic writes, so that a failed or bad command
// never leaves a half-written or corrupted file behind.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace pitch::runs {

/// Writes `content` to `path` atomically: a temporary file beside it, fsync, rename.
/// Throws std::runtime_error naming the path on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file; throws InputError naming the path when it cannot.
std::string read_file(const std::filesystem::path& path);

/// Makes `dir` ready for a new run: created if absent; an existing pitch run directory
/// (it holds manifest.json) is emptied; any other non-empty directory is refused (InputError),
/// so that no file of the user's is ever deleted.
void prepare_run_dir(const std::filesystem::path& dir);

/// The default run directory: runs/<world>-<what>-<seed>.
std::filesystem::path default_run_dir(const std::string& world, const std::string& what,
                                      std::uint64_t seed);

/// Shortest text that reads back as the same double (std::to_chars).
std::string format_double(double x);

/// A 64-bit value as 16 hex digits.
std::string hex64(std::uint64_t x);

}  // namespace pitch::runs
