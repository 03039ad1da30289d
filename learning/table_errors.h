// pitch::learning: errors raised by tables and table files.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace pitch::learning {

/// A table that would exceed its memory limit (or could not be allocated); says the sizes.
class TableTooLarge : public std::runtime_error {
 public:
  /// `what` names the table kind, its dimensions, the bytes needed and the limit.
  TableTooLarge(const std::string& kind, std::uint64_t states, std::uint64_t actions,
                std::uint64_t bytes, std::uint64_t limit);
  /// Bytes the table would need (UINT64_MAX when the size overflows).
  std::uint64_t bytes() const { return bytes_; }
  /// The memory limit it was checked against.
  std::uint64_t limit() const { return limit_; }

 private:
  std::uint64_t bytes_;
  std::uint64_t limit_;
};

/// A table file that cannot be written or read: `what` names the file and the reason.
class TableFileError : public std::runtime_error {
 public:
  /// What went wrong, in `reason`, with file `path`.
  TableFileError(const std::string& path, const std::string& reason);
  /// The file concerned.
  const std::string& path() const { return path_; }
  /// The reason alone (e.g. "truncated: ...", "checksum mismatch ...").
  const std::string& reason() const { return reason_; }

 private:
  std::string path_;
  std::string reason_;
};

/// Default memory limit of one table: 4 GiB.
inline constexpr std::uint64_t kDefaultMaxTableBytes = 4ULL << 30;

/// a * b, or UINT64_MAX when the product overflows.
constexpr std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r = 0;
  return __builtin_mul_overflow(a, b, &r) ? UINT64_MAX : r;
}

/// a + b, or UINT64_MAX when the sum overflows.
constexpr std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) {
  std::uint64_t r = 0;
  return __builtin_add_overflow(a, b, &r) ? UINT64_MAX : r;
}

}  // namespace pitch::learning
