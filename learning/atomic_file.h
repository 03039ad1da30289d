// pitch::learning: the one atomic file writer of the project (namespace pitch::learning, the
// bottom module, so that every module that writes files links it: table files here, run,
// checkpoint and trajectory files in pitch::runs, reports and PNGs in pitch::report).
//
// The durability rule, the same for every file pitch writes:
//   1. the content goes to a temporary file beside the target, `<target>.tmp.<pid>.<n>` (n a
//      per-process counter, so that threads never share one), created with mode 0644;
//   2. the temporary file is fsynced and closed (a failure here is an error);
//   3. it is renamed over the target (atomic: a reader sees the old or the new file, never a
//      mix);
//   4. the target's directory is fsynced, so that the rename itself survives a power cut
//      (best effort: a file system that refuses fsync on a directory is not an error, the new
//      content is in place already).
// On any failure before the rename the temporary file is removed, the target is left as it was
// and FileWriteError is thrown, naming the target and the system's reason (strerror).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pitch::learning {

/// A file that could not be written: `what()` is "<path>: <reason>", e.g.
/// "runs/x/metrics.csv: write failed: No space left on device".
class FileWriteError : public std::runtime_error {
 public:
  /// What went wrong (`reason`, ending with strerror) writing `path`.
  FileWriteError(const std::string& path, const std::string& reason);
  /// The target file.
  const std::string& path() const { return path_; }
  /// The reason alone, e.g. "write failed: No space left on device".
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

/// A file being written atomically by the rule above: the constructor creates the temporary
/// file, write() appends to it, commit() makes it the target. Destroyed without commit() (an
/// exception in the caller's streaming code), it removes the temporary file and leaves the
/// target untouched. Not copyable; one thread at a time.
class AtomicFile {
 public:
  /// Creates the temporary file beside `path`; FileWriteError "cannot create a temporary file
  /// beside it: ..." when the directory refuses (absent, not a directory, read-only, ...).
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends `n` bytes, through a 64 KiB buffer (so many small writes cost few system calls);
  /// FileWriteError "write failed: ..." here or at commit() (the temporary file is removed).
  void write(const void* data, std::size_t n);
  /// Appends text.
  void write(std::string_view text) { write(text.data(), text.size()); }

  /// fsync, close, rename over the target, fsync the directory. FileWriteError on failure (the
  /// temporary file is removed, the target untouched). Call at most once.
  void commit();

  /// The target file.
  const std::filesystem::path& path() const { return path_; }
  /// The temporary file written until commit().
  const std::filesystem::path& temporary_path() const { return tmp_; }

 private:
  static constexpr std::size_t kBufferBytes = 64 * 1024;
  void flush();
  void write_through(const char* p, std::size_t n);
  [[noreturn]] void fail(const std::string& what, int err);

  std::filesystem::path path_;
  std::string buffer_;
  std::filesystem::path tmp_;
  int fd_ = -1;
  bool committed_ = false;
};

/// Writes `content` to `path` by the rule above; FileWriteError on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);
/// Writes bytes (e.g. an encoded PNG) to `path` by the rule above; FileWriteError on failure.
void write_file_atomic(const std::filesystem::path& path, std::span<const std::uint8_t> content);

/// fsyncs directory `dir` ("" is the current directory), best effort like step 4 of the rule:
/// makes removals and renames in it durable. For callers that delete files (old checkpoint
/// generations); a write by this writer syncs its directory itself.
void sync_directory(const std::filesystem::path& dir);

/// Whether a file name is one of the writer's temporary files (`<name>.tmp.<digits>` or
/// `<name>.tmp.<digits>.<digits>`): what a process killed mid-write leaves behind.
bool is_atomic_temporary(std::string_view file_name);

}  // namespace pitch::learning
