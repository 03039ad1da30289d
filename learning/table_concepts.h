// pitch::learning: the compile-time interface shared by QTable and SparseQTable.
#pragma once

#include <concepts>
#include <cstdint>

namespace pitch::learning {

/// A Q(s, a) table: dense or sparse. Updates and policies are templates over it, so the
/// dense training loop has no virtual call per update.
template <class T>
concept ActionValueTable = requires(T t, const T ct, std::uint32_t s, std::uint32_t a) {
  { ct.num_states() } -> std::convertible_to<std::uint32_t>;
  { ct.num_actions() } -> std::convertible_to<std::uint32_t>;
  { ct.value(s, a) } -> std::convertible_to<float>;
  { t.at(s, a) } -> std::same_as<float&>;
  { ct.row(s) } -> std::same_as<const float*>;
  { ct.max_value(s) } -> std::convertible_to<float>;
  { ct.memory_bytes() } -> std::convertible_to<std::uint64_t>;
};

}  // namespace pitch::learning
