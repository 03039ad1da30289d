// pitch::learning: the dense state-value table for TD(0).
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>

#include "learning/aligned_buffer.h"
#include "learning/table_errors.h"

namespace pitch::learning {

/// Dense V(s): float32, one value per state, 64-byte aligned.
class VTable {
 public:
  /// `states` entries set to `initial`; refuses tables over `max_bytes` with TableTooLarge.
  explicit VTable(std::uint32_t states, float initial = 0.0f,
                  std::uint64_t max_bytes = kDefaultMaxTableBytes)
      : states_(states), initial_(initial), values_(allocate(states, initial, max_bytes)) {}

  /// Bytes a table of `states` values needs (the `actions` argument is ignored, kept for symmetry).
  static constexpr std::uint64_t bytes_for(std::uint64_t states, std::uint64_t /*actions*/ = 1) {
    return saturating_mul(states, sizeof(float));
  }
  /// Bytes this table's values occupy.
  std::uint64_t memory_bytes() const { return bytes_for(states_); }

  /// Number of states.
  std::uint32_t num_states() const { return states_; }
  /// Always 1: a state-value table has one column.
  std::uint32_t num_actions() const { return 1; }
  /// The value unvisited entries started with.
  float initial_value() const { return initial_; }
  /// V(s), mutable (unchecked).
  float& at(std::uint32_t s) { return values_[s]; }
  /// V(s) (unchecked).
  float value(std::uint32_t s) const { return values_[s]; }
  /// V(s), mutable (unchecked).
  float& operator()(std::uint32_t s) { return values_[s]; }
  /// V(s) (unchecked).
  float operator()(std::uint32_t s) const { return values_[s]; }
  /// All values.
  float* data() { return values_.data(); }
  /// All values.
  const float* data() const { return values_.data(); }
  /// Number of values.
  std::size_t size() const { return values_.size(); }

 private:
  static AlignedBuffer<float> allocate(std::uint32_t states, float initial,
                                       std::uint64_t max_bytes) {
    if (states == 0) throw std::invalid_argument("VTable: states must be positive (got 0)");
    const std::uint64_t bytes = bytes_for(states);
    if (bytes > max_bytes) throw TableTooLarge("VTable", states, 1, bytes, max_bytes);
    try {
      return AlignedBuffer<float>(states, initial);
    } catch (const std::bad_alloc&) {
      throw TableTooLarge("VTable (allocation failed)", states, 1, bytes, max_bytes);
    }
  }

  std::uint32_t states_;
  float initial_;
  AlignedBuffer<float> values_;
};

}  // namespace pitch::learning
