// pitch CLI output files: the one output-directory rule (what pitch may create, replace or
// must refuse), names that become paths, and atomic writes (the one writer of
// learning/atomic_file.h, re-exported), so that a failed, bad or killed command never leaves a
// half-written file behind and never deletes a file of the user's.
#pragma once

#include <charconv>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "learning/atomic_file.h"

namespace pitch::runs {

/// The name of the file that marks a directory as pitch's.
inline constexpr const char* kManifestFile = "manifest.json";
/// manifest.json's "format" value.
inline constexpr const char* kManifestFormat = "pitch-manifest";

/// Why pitch may not write the file `path` ("" when it may): the one writing rule for files.
/// Refused, without opening anything: a directory, character or block device, FIFO or socket
/// (behind a symlink too), a symlink of any kind (pitch writes none, and the rename would
/// replace the user's link), a parent that is not a directory, and an existing regular file
/// that does not begin with `signature`: the bytes every file of its type pitch writes begins
/// with (a JUnit file's or a golden file's first line), which is what proves the file is
/// pitch's. An empty signature is for files inside a directory pitch prepared
/// (prepare_output_dir), whose manifest already proves that every regular file in it is pitch's.
/// An absent file may be written.
std::string output_file_problem(const std::filesystem::path& path, std::string_view signature = {});

/// InputError "<path>: will not write: <why>" when output_file_problem says no: before
/// anything is trained or written, for front ends that check their output paths first.
void check_output_file(const std::filesystem::path& path, std::string_view signature = {});

/// check_output_file(path, signature), then the one atomic writer (learning/atomic_file.h): a
/// temporary file beside `path`, fsync, rename, directory fsync. InputError when the rule
/// refuses; learning::FileWriteError (a std::runtime_error, exit 1) naming the path when the
/// machine does (a full disk). `content` must itself begin with `signature`.
void write_output_file(const std::filesystem::path& path, std::string_view content,
                       std::string_view signature = {});

/// write_output_file without a signature: for the files of a directory pitch prepared.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);
/// The same for bytes (an encoded PNG).
void write_file_atomic(const std::filesystem::path& path, std::span<const std::uint8_t> content);

/// Reads a whole regular file by the one reader rule (learning/input_file.h); throws InputError
/// naming the path when it cannot, when it is not a regular file (a device would never end, a
/// FIFO never opens) or when it is larger than `max_bytes` (checked before allocating).
std::string read_file(const std::filesystem::path& path,
                      std::uint64_t max_bytes = std::uint64_t{1} << 32);

/// Whether `name` is one of pitch's own temporary files (`<file>.tmp.<pid>.<n>` of the atomic
/// writer, `<file>.tmp.<pid>` of older versions, the legacy
/// `.pitch-write-test` probe): what a command killed mid-write leaves behind.
bool is_pitch_temporary(const std::string& name);

/// The smallest manifest.json that marks a directory as pitch's: format, what, version.
/// `what` is the directory's kind: "run", "sweep", "report", "eval" or "images".
nlohmann::json directory_manifest(std::string_view what);

/// Why `manifest` is not a valid pitch manifest of a `what` directory ("" when it is). A
/// manifest of pitch 0.x before "what" existed (kind train or simulate) counts as a run's.
std::string manifest_problem(const nlohmann::json& manifest, std::string_view what);

/// Why pitch may not write into `dir` as a `what` directory ("" when it may): the one rule.
/// Allowed: an absent or empty directory, one holding only pitch's temporary files, one whose
/// manifest.json is a valid pitch manifest of `what`. Never touches the disk.
std::string output_dir_problem(const std::filesystem::path& dir, std::string_view what);

/// Makes `dir` ready for a new `what` directory by the rule of output_dir_problem (else
/// InputError naming the directory and why): created if absent, emptied when it is pitch's
/// (manifest.json removed last, so that a kill while emptying leaves it pitch's), and marked
/// with directory_manifest(what) at once, so that a directory killed at any moment later is
/// still recognised as pitch's and can be replaced by the same command.
void prepare_output_dir(const std::filesystem::path& dir, std::string_view what);

/// prepare_output_dir(dir, "run"): the run directory of `pitch train` and `pitch simulate`.
void prepare_run_dir(const std::filesystem::path& dir);

/// Checks a name that becomes one path component (a world's or sweep's name, a job id):
/// InputError "<where>: <why>" when it is empty, longer than 128 bytes, starts with a dot,
/// holds a path separator, a NUL or a control character, or is "." or "..".
void check_path_name(const std::string& name, const std::string& where);

/// The default run directory: runs/<world>-<what>-<seed>. InputError when the world's name
/// cannot be a path component (check_path_name) or the directory would leave runs/.
std::filesystem::path default_run_dir(const std::string& world, const std::string& what,
                                      std::uint64_t seed);

/// Shortest text that reads back as the same double (std::to_chars).
std::string format_double(double x);

/// A 64-bit value as 16 hex digits.
std::string hex64(std::uint64_t x);

/// The inverse of hex64: exactly 16 hex digits, else nullopt.
std::optional<std::uint64_t> parse_hex64(std::string_view text);

/// Whether `text` is a whole number of type T in plain digits and nothing else (std::from_chars
/// over the whole text; no sign for unsigned T, no spaces); the value into `out`.
template <class T>
bool parse_whole(std::string_view text, T& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return !text.empty() && ec == std::errc() && ptr == end;
}

}  // namespace pitch::runs
