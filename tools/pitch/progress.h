// pitch CLI progress: a bar with rate and ETA on a terminal, a plain line every 10% otherwise,
// nothing with --quiet. Writes to stderr so stdout stays parseable.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace pitch::cli {

/// Reports progress of `total` units of work named `unit` ("episodes").
class Progress {
 public:
  /// A reporter; `quiet` silences it.
  Progress(std::string label, std::int64_t total, std::string unit, bool quiet);
  /// Records that `done` units are finished; `extra` is shown after the rate.
  void update(std::int64_t done, const std::string& extra = "");
  /// Ends the bar's line.
  void finish();

 private:
  std::string label_;
  std::int64_t total_;
  std::string unit_;
  bool quiet_;
  bool tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace pitch::cli
