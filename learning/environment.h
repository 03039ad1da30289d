// pitch::learning: the episodic tabular environment the trainer runs on. Textbook worlds
// implement it here; physics experiments implement it in agents/ (a step may be expensive).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "learning/rng.h"

namespace pitch::learning {

/// The outcome of one decision step.
struct Step {
  std::uint32_t next_state =
      0;                   ///< state after the step (meaningless for bootstrapping if terminal)
  double reward = 0.0;     ///< reward of the step
  bool terminal = false;   ///< episode ended in a terminal state (bootstrap 0)
  bool truncated = false;  ///< episode cut off (time limit, fault): bootstrap from next_state
  bool success = false;    ///< the episode's goal was reached (meaningful when it ends)
};

/// Named per-episode metric values an environment adds to the trainer's records.
using Metrics = std::vector<std::pair<std::string, double>>;

/// An episodic MDP with finite states and actions, driven through a caller-owned Rng.
class Environment {
 public:
  virtual ~Environment() = default;
  /// Number of states; states are 0 .. num_states()-1.
  virtual std::uint32_t num_states() const = 0;
  /// Number of actions; actions are 0 .. num_actions()-1.
  virtual std::uint32_t num_actions() const = 0;
  /// Starts an episode; returns the initial state. All randomness comes from `rng`.
  virtual std::uint32_t reset(Rng& rng) = 0;
  /// Applies `action` in the current state.
  virtual Step step(std::uint32_t action, Rng& rng) = 0;
  /// Appends this episode's own metric columns (called once after each episode ends, before
  /// the next reset); names must be the same every episode.
  virtual void episode_metrics(Metrics& out) const { (void)out; }
  /// Names of the columns episode_metrics() appends, for headers written before episode 1.
  virtual std::vector<std::string> metric_names() const { return {}; }
};

}  // namespace pitch::learning
