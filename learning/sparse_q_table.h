// pitch::learning: a hashed action-value table for state spaces too large to hold densely.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "learning/table_errors.h"

namespace pitch::learning {

/// Sparse Q(s, a): rows are created on first write and read as `initial` before that.
/// Same interface as QTable (the ActionValueTable concept); a row pointer from
/// mutable_row()/at() is invalidated when a later write creates a new row.
class SparseQTable {
 public:
  /// An empty table over `states` x `actions`; a write that would push memory_bytes()
  /// over `max_bytes` throws TableTooLarge.
  SparseQTable(std::uint32_t states, std::uint32_t actions, float initial = 0.0f,
               std::uint64_t max_bytes = kDefaultMaxTableBytes)
      : states_(states),
        actions_(actions),
        initial_(initial),
        max_bytes_(max_bytes),
        default_row_(actions, initial) {
    if (states == 0 || actions == 0)
      throw std::invalid_argument("SparseQTable: states and actions must be positive (got " +
                                  std::to_string(states) + " x " + std::to_string(actions) + ")");
  }

  /// Estimated bytes of a sparse table holding `rows` stored rows of `actions` values.
  static constexpr std::uint64_t bytes_for(std::uint64_t rows, std::uint64_t actions) {
    return saturating_mul(rows,
                          saturating_add(saturating_mul(actions, sizeof(float)), kRowOverhead));
  }
  /// Estimated bytes this table occupies now (values, keys and hash nodes).
  std::uint64_t memory_bytes() const { return bytes_for(rows_.size(), actions_); }

  /// Number of states.
  std::uint32_t num_states() const { return states_; }
  /// Number of actions.
  std::uint32_t num_actions() const { return actions_; }
  /// The value of entries never written.
  float initial_value() const { return initial_; }
  /// Number of stored rows.
  std::size_t stored_rows() const { return row_states_.size(); }
  /// The state of stored row `i`, in creation order.
  std::uint32_t stored_state(std::size_t i) const { return row_states_[i]; }
  /// Whether state s has a stored row.
  bool contains(std::uint32_t s) const { return rows_.count(s) != 0; }

  /// Q(s, a), mutable; creates the row of s if needed.
  float& at(std::uint32_t s, std::uint32_t a) { return mutable_row(s)[a]; }
  /// Q(s, a); `initial_value()` for a state never written.
  float value(std::uint32_t s, std::uint32_t a) const { return row(s)[a]; }
  /// Q(s, a), mutable; creates the row of s if needed.
  float& operator()(std::uint32_t s, std::uint32_t a) { return at(s, a); }
  /// Q(s, a).
  float operator()(std::uint32_t s, std::uint32_t a) const { return value(s, a); }
  /// The num_actions() values of s (a row of initial values if s was never written).
  const float* row(std::uint32_t s) const {
    auto it = rows_.find(s);
    return it == rows_.end() ? default_row_.data() : values_.data() + it->second;
  }
  /// The num_actions() values of s, mutable; creates the row if needed.
  float* mutable_row(std::uint32_t s) {
    auto it = rows_.find(s);
    if (it != rows_.end()) return values_.data() + it->second;
    if (bytes_for(rows_.size() + 1, actions_) > max_bytes_)
      throw TableTooLarge("SparseQTable (" + std::to_string(rows_.size() + 1) + " stored rows)",
                          states_, actions_, bytes_for(rows_.size() + 1, actions_), max_bytes_);
    const std::size_t offset = values_.size();
    values_.insert(values_.end(), default_row_.begin(), default_row_.end());
    rows_.emplace(s, offset);
    row_states_.push_back(s);
    return values_.data() + offset;
  }
  /// max_a Q(s, a).
  float max_value(std::uint32_t s) const {
    const float* r = row(s);
    float best = r[0];
    for (std::uint32_t a = 1; a < actions_; ++a) best = r[a] > best ? r[a] : best;
    return best;
  }

 private:
  // Per stored row beyond its values: the key list, a hash node (key, offset, next, hash)
  // and a bucket pointer.
  static constexpr std::uint64_t kRowOverhead = 4 + 32 + 8;

  std::uint32_t states_;
  std::uint32_t actions_;
  float initial_;
  std::uint64_t max_bytes_;
  std::vector<float> default_row_;
  std::vector<float> values_;
  std::vector<std::uint32_t> row_states_;
  std::unordered_map<std::uint32_t, std::size_t> rows_;
};

}  // namespace pitch::learning
