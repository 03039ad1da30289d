// pitch::learning: the tabular update rules, one small function each. Each returns the TD error
// (target - old value); terminal transitions bootstrap 0.
#pragma once

#include <cstdint>
#include <span>

#include "learning/table_concepts.h"
#include "learning/v_table.h"

namespace pitch::learning {

/// TD(0): V(s) += alpha [r + gamma V(s') - V(s)].
inline float td0_update(VTable& v, std::uint32_t s, double r, std::uint32_t s2, double alpha,
                        double gamma, bool terminal) {
  const double target = r + (terminal ? 0.0 : gamma * v.value(s2));
  float& x = v.at(s);
  const double delta = target - x;
  x = static_cast<float>(x + alpha * delta);
  return static_cast<float>(delta);
}

/// Q-learning: Q(s,a) += alpha [r + gamma max_a' Q(s',a') - Q(s,a)].
template <ActionValueTable Q>
inline float q_learning_update(Q& q, std::uint32_t s, std::uint32_t a, double r, std::uint32_t s2,
                               double alpha, double gamma, bool terminal) {
  const double target = r + (terminal ? 0.0 : gamma * q.max_value(s2));
  float& x = q.at(s, a);
  const double delta = target - x;
  x = static_cast<float>(x + alpha * delta);
  return static_cast<float>(delta);
}

/// SARSA: Q(s,a) += alpha [r + gamma Q(s',a') - Q(s,a)], a' the behaviour policy's next action.
template <ActionValueTable Q>
inline float sarsa_update(Q& q, std::uint32_t s, std::uint32_t a, double r, std::uint32_t s2,
                          std::uint32_t a2, double alpha, double gamma, bool terminal) {
  const double target = r + (terminal ? 0.0 : gamma * q.value(s2, a2));
  float& x = q.at(s, a);
  const double delta = target - x;
  x = static_cast<float>(x + alpha * delta);
  return static_cast<float>(delta);
}

}  // namespace pitch::learning
