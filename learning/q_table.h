// pitch::learning: the dense action-value table, float32, states x actions, row-major.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>

#include "learning/aligned_buffer.h"
#include "learning/table_errors.h"

namespace pitch::learning {

/// Dense Q(s, a): float32, row-major (a state's actions are contiguous), 64-byte aligned.
/// Satisfies the ActionValueTable concept (table_concepts.h) together with SparseQTable.
class QTable {
 public:
  /// `states` x `actions` entries set to `initial`; refuses tables over `max_bytes` with
  /// TableTooLarge (checked before allocating) and zero dimensions with std::invalid_argument.
  QTable(std::uint32_t states, std::uint32_t actions, float initial = 0.0f,
         std::uint64_t max_bytes = kDefaultMaxTableBytes)
      : states_(states),
        actions_(actions),
        initial_(initial),
        values_(allocate(states, actions, initial, max_bytes)) {}

  /// Bytes a dense table of these dimensions needs (UINT64_MAX on overflow).
  static constexpr std::uint64_t bytes_for(std::uint64_t states, std::uint64_t actions) {
    return saturating_mul(saturating_mul(states, actions), sizeof(float));
  }
  /// Bytes this table's values occupy.
  std::uint64_t memory_bytes() const { return bytes_for(states_, actions_); }

  /// Number of states.
  std::uint32_t num_states() const { return states_; }
  /// Number of actions.
  std::uint32_t num_actions() const { return actions_; }
  /// The value unvisited entries started with.
  float initial_value() const { return initial_; }

  /// Q(s, a), mutable (unchecked).
  float& at(std::uint32_t s, std::uint32_t a) { return values_[index(s, a)]; }
  /// Q(s, a) (unchecked).
  float value(std::uint32_t s, std::uint32_t a) const { return values_[index(s, a)]; }
  /// Q(s, a), mutable (unchecked).
  float& operator()(std::uint32_t s, std::uint32_t a) { return at(s, a); }
  /// Q(s, a) (unchecked).
  float operator()(std::uint32_t s, std::uint32_t a) const { return value(s, a); }
  /// The num_actions() values of state s.
  const float* row(std::uint32_t s) const { return values_.data() + index(s, 0); }
  /// The num_actions() values of state s, mutable.
  float* mutable_row(std::uint32_t s) { return values_.data() + index(s, 0); }
  /// max_a Q(s, a).
  float max_value(std::uint32_t s) const {
    const float* r = row(s);
    float best = r[0];
    for (std::uint32_t a = 1; a < actions_; ++a) best = r[a] > best ? r[a] : best;
    return best;
  }

  /// All states * actions values, row-major.
  float* data() { return values_.data(); }
  /// All states * actions values, row-major.
  const float* data() const { return values_.data(); }
  /// Number of values (states * actions).
  std::size_t size() const { return values_.size(); }
  /// Sets every entry to `v`.
  void fill(float v) {
    for (std::size_t i = 0; i < values_.size(); ++i) values_[i] = v;
  }

 private:
  std::size_t index(std::uint32_t s, std::uint32_t a) const {
    return static_cast<std::size_t>(s) * actions_ + a;
  }
  static AlignedBuffer<float> allocate(std::uint32_t states, std::uint32_t actions, float initial,
                                       std::uint64_t max_bytes) {
    if (states == 0 || actions == 0)
      throw std::invalid_argument("QTable: states and actions must be positive (got " +
                                  std::to_string(states) + " x " + std::to_string(actions) + ")");
    const std::uint64_t bytes = bytes_for(states, actions);
    if (bytes > max_bytes) throw TableTooLarge("QTable", states, actions, bytes, max_bytes);
    try {
      return AlignedBuffer<float>(static_cast<std::size_t>(states) * actions, initial);
    } catch (const std::bad_alloc&) {
      throw TableTooLarge("QTable (allocation failed)", states, actions, bytes, max_bytes);
    }
  }

  std::uint32_t states_;
  std::uint32_t actions_;
  float initial_;
  AlignedBuffer<float> values_;
};

}  // namespace pitch::learning
