// pitch::learning: policies, separate objects wrapping a table (they never modify it).
#pragma once

#include <bit>
#include <cstdint>

#include "learning/rng.h"
#include "learning/schedule.h"  // check_range
#include "learning/table_concepts.h"

namespace pitch::learning {

/// argmax over a fixed number N <= 32 of values, ties broken by `rng`; fully unrolled, branch-free
/// except for the (rare in a trained table) tie.
template <std::uint32_t N>
inline std::uint32_t argmax_random_tie_fixed(const float* values, Rng& rng) {
  static_assert(N >= 1 && N <= 32);
  float best = values[0];
  for (std::uint32_t a = 1; a < N; ++a) best = values[a] > best ? values[a] : best;
  std::uint32_t mask = 0;
  for (std::uint32_t a = 0; a < N; ++a) mask |= static_cast<std::uint32_t>(values[a] == best) << a;
  if ((mask & (mask - 1)) != 0) {
    for (std::uint32_t k = rng.below(static_cast<std::uint32_t>(std::popcount(mask))); k > 0; --k)
      mask &= mask - 1;
  }
  return mask == 0 ? 0 : static_cast<std::uint32_t>(std::countr_zero(mask));  // 0 only for NaN
}

/// argmax over `n` values of any type (float tables, double linear values); ties broken
/// uniformly at random by `rng` (no draw when unique).
template <typename T>
std::uint32_t argmax_random_tie_scan(const T* values, std::uint32_t n, Rng& rng) {
  T best = values[0];
  std::uint32_t pick = 0, count = 1;
  for (std::uint32_t a = 1; a < n; ++a) {
    if (values[a] > best) {
      best = values[a];
      pick = a;
      count = 1;
    } else if (values[a] == best) {
      ++count;
    }
  }
  if (count == 1) return pick;
  std::uint32_t k = rng.below(count);
  for (std::uint32_t a = pick;; ++a)
    if (values[a] == best && k-- == 0) return a;
}

/// argmax over `n` values; ties broken uniformly at random by `rng` (no draw when unique).
inline std::uint32_t argmax_random_tie(const float* values, std::uint32_t n, Rng& rng) {
  switch (n) {
    case 4:
      return argmax_random_tie_fixed<4>(values, rng);
    case 5:
      return argmax_random_tie_fixed<5>(values, rng);
    default:
      return argmax_random_tie_scan(values, n, rng);
  }
}

/// Greedy: argmax_a Q(s, a), ties broken at random with the caller's seeded Rng.
template <ActionValueTable Q>
class GreedyPolicy {
 public:
  /// A greedy policy over `q` (kept by reference; it must outlive the policy).
  explicit GreedyPolicy(const Q& q) : q_(&q) {}
  /// The greedy action in state s.
  std::uint32_t action(std::uint32_t s, Rng& rng) const {
    return argmax_random_tie(q_->row(s), q_->num_actions(), rng);
  }
  /// The table it reads.
  const Q& table() const { return *q_; }

 private:
  const Q* q_;
};

/// Epsilon-greedy: with probability epsilon a uniformly random action (any of them), else greedy.
template <ActionValueTable Q>
class EpsilonGreedyPolicy {
 public:
  /// Over `q` with exploration `epsilon` in [0, 1] (std::invalid_argument otherwise).
  EpsilonGreedyPolicy(const Q& q, double epsilon) : q_(&q) { set_epsilon(epsilon); }
  /// Changes epsilon; refuses values outside [0, 1].
  void set_epsilon(double epsilon) {
    check_range("epsilon", epsilon, 0.0, 1.0);
    epsilon_ = epsilon;
  }
  /// Current epsilon.
  double epsilon() const { return epsilon_; }
  /// An action in state s. One 64-bit draw decides both whether to explore (its top 53 bits)
  /// and the random action (its low 32 bits); the greedy action is computed either way and the
  /// choice is a select, not a branch, so a 10% exploration rate costs no mispredictions.
  std::uint32_t action(std::uint32_t s, Rng& rng) const {
    const std::uint64_t x = rng.next();
    const std::uint32_t n = q_->num_actions();
    const bool explore = static_cast<double>(x >> 11) * 0x1.0p-53 < epsilon_;
    const auto random = static_cast<std::uint32_t>(((x & 0xFFFFFFFFULL) * n) >> 32);
    const std::uint32_t greedy = argmax_random_tie(q_->row(s), n, rng);
    return explore ? random : greedy;
  }
  /// The table it reads.
  const Q& table() const { return *q_; }

 private:
  const Q* q_;
  double epsilon_ = 0.0;
};

}  // namespace pitch::learning
