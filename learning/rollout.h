// pitch::learning: following a table's greedy policy through an environment (no learning).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <variant>
#include <vector>

#include "learning/environment.h"
#include "learning/policy.h"
#include "learning/q_table.h"
#include "learning/sparse_q_table.h"

namespace pitch::learning {

/// A dense or a sparse Q table.
using AnyQTable = std::variant<QTable, SparseQTable>;

/// The trajectory of one greedy episode.
struct Rollout {
  std::vector<std::uint32_t> states;   ///< start state, then the state after every step
  std::vector<std::uint32_t> actions;  ///< the action taken in states[i]
  double total_reward = 0.0;           ///< sum of rewards
  bool terminal = false;               ///< ended in a terminal state
  bool success = false;                ///< the environment reported success
  /// The path came back to a state it had visited (states.back() == states[loop_start]) and
  /// was stopped there: a greedy path to a goal never needs to revisit a state, and one that
  /// does would, without ties, cycle to the step cap.
  bool loop = false;
  std::size_t loop_start = 0;  ///< index in `states` of the revisited state's first visit
  /// Decisions in the loop (0 unless loop).
  std::size_t loop_length() const { return loop ? states.size() - 1 - loop_start : 0; }
  /// Number of steps taken.
  std::size_t steps() const { return actions.size(); }
};

/// Resets `env` and follows the greedy policy of `q` (random tie-breaking from `rng`) until a
/// terminal or truncated step, `max_steps` steps, or (when `stop_at_loop`) the first return to
/// a state already visited (Rollout::loop).
template <ActionValueTable Q>
Rollout greedy_rollout(Environment& env, const Q& q, std::size_t max_steps, Rng& rng,
                       bool stop_at_loop = true) {
  GreedyPolicy<Q> policy(q);
  Rollout out;
  std::uint32_t s = env.reset(rng);
  out.states.push_back(s);
  std::unordered_map<std::uint32_t, std::size_t> first_visit{{s, 0}};
  for (std::size_t t = 0; t < max_steps; ++t) {
    const std::uint32_t a = policy.action(s, rng);
    const Step step = env.step(a, rng);
    out.actions.push_back(a);
    out.states.push_back(step.next_state);
    out.total_reward += step.reward;
    s = step.next_state;
    if (step.terminal || step.truncated) {
      out.terminal = step.terminal;
      out.success = step.success;
      break;
    }
    if (stop_at_loop) {
      const auto [it, fresh] = first_visit.try_emplace(s, out.states.size() - 1);
      if (!fresh) {
        out.loop = true;
        out.loop_start = it->second;
        break;
      }
    }
  }
  return out;
}

/// greedy_rollout on whichever table `q` holds.
inline Rollout greedy_rollout(Environment& env, const AnyQTable& q, std::size_t max_steps, Rng& rng,
                              bool stop_at_loop = true) {
  return std::visit(
      [&](const auto& t) { return greedy_rollout(env, t, max_steps, rng, stop_at_loop); }, q);
}

}  // namespace pitch::learning
