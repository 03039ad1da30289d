// pitch::learning: visit counts n(key), for the 1/n step-size schedule (per state-action) and
// for the decisions a run made in each state (per state, written with the run's tables).
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "learning/table_errors.h"

namespace pitch::learning {

/// Per-entry visit counters, dense (one uint32 per key) or hashed (only visited keys).
class VisitCounts {
 public:
  /// No counters (the schedule does not need them).
  VisitCounts() = default;
  /// Counters for keys 0 .. size-1, dense or hashed; a dense array over `max_bytes` throws
  /// TableTooLarge.
  VisitCounts(std::uint64_t size, bool sparse, std::uint64_t max_bytes = kDefaultMaxTableBytes)
      : sparse_(sparse), size_(size) {
    if (!sparse) {
      const std::uint64_t bytes = saturating_mul(size, sizeof(std::uint32_t));
      if (bytes > max_bytes) throw TableTooLarge("VisitCounts", size, 1, bytes, max_bytes);
      dense_.assign(size, 0);
    }
  }
  /// Adds one visit to `key` and returns the new count (saturating at 2^32-1).
  std::uint64_t increment(std::uint64_t key) {
    std::uint32_t& n = sparse_ ? hashed_[key] : dense_[key];
    if (n != UINT32_MAX) ++n;
    return n;
  }
  /// Sets the visits of `key` (restoring a checkpoint); 0 leaves a hashed table without it.
  void set(std::uint64_t key, std::uint32_t count) {
    if (sparse_) {
      if (count == 0)
        hashed_.erase(key);
      else
        hashed_[key] = count;
    } else {
      dense_[key] = count;
    }
  }
  /// Visits of `key` so far.
  std::uint64_t count(std::uint64_t key) const {
    if (!sparse_) return dense_[key];
    auto it = hashed_.find(key);
    return it == hashed_.end() ? 0 : it->second;
  }
  /// Every (key, count) with a non-zero count, keys ascending (the same list whatever order
  /// the keys were counted or restored in).
  std::vector<std::pair<std::uint64_t, std::uint32_t>> nonzero() const {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> out;
    if (sparse_) {
      out.assign(hashed_.begin(), hashed_.end());
      std::sort(out.begin(), out.end());
    } else {
      for (std::uint64_t k = 0; k < dense_.size(); ++k)
        if (dense_[k] != 0) out.emplace_back(k, dense_[k]);
    }
    return out;
  }
  /// Sum of all counts.
  std::uint64_t total() const {
    std::uint64_t n = 0;
    if (sparse_) {
      for (const auto& kv : hashed_) n += kv.second;
    } else {
      for (const std::uint32_t c : dense_) n += c;
    }
    return n;
  }
  /// Number of keys.
  std::uint64_t size() const { return size_; }
  /// Whether counters are hashed.
  bool sparse() const { return sparse_; }

 private:
  bool sparse_ = false;
  std::uint64_t size_ = 0;
  std::vector<std::uint32_t> dense_;
  std::unordered_map<std::uint64_t, std::uint32_t> hashed_;
};

}  // namespace pitch::learning
