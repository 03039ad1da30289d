// pitch::learning: the episodic tabular environment in which several learning agents act at once
// (team play). Every decision epoch takes one action per agent and gives each agent its own
// Step; an episode ends for all agents at the same step. The single-agent Environment is the
// one-agent case (the Trainer adapts it).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "learning/environment.h"
#include "learning/rng.h"

namespace pitch::learning {

/// An episodic multi-agent MDP with finite states and actions shared by all agents.
class MultiAgentEnvironment {
 public:
  virtual ~MultiAgentEnvironment() = default;
  /// Number of states of each agent's observation; states are 0 .. num_states()-1.
  virtual std::uint32_t num_states() const = 0;
  /// Number of actions of each agent.
  virtual std::uint32_t num_actions() const = 0;
  /// Number of learning agents (>= 1).
  virtual int num_agents() const = 0;
  /// The team of agent `agent`: under optimized SARSA an agent shares its experience with the
  /// other agents of its team.
  virtual int team(int agent) const = 0;
  /// Starts an episode; writes every agent's initial state. All randomness comes from `rng`.
  virtual void reset(Rng& rng, std::span<std::uint32_t> states) = 0;
  /// Applies one action per agent; writes every agent's Step. When the episode ends, every
  /// agent's Step says so (terminal or truncated).
  virtual void step(std::span<const std::uint32_t> actions, Rng& rng, std::span<Step> steps) = 0;
  /// Appends this episode's own metric columns (as Environment::episode_metrics).
  virtual void episode_metrics(Metrics& out) const { (void)out; }
  /// Names of the columns episode_metrics() appends.
  virtual std::vector<std::string> metric_names() const { return {}; }
  /// Length of each agent's vector of real state variables (0: the environment offers none;
  /// the Trainer's linear team actors need them).
  virtual int num_variables() const { return 0; }
  /// Writes agent `agent`'s num_variables() state variables of the current state (after reset
  /// or step) into `out`.
  virtual void features(int agent, std::span<double> out) const {
    (void)agent;
    (void)out;
  }
};

}  // namespace pitch::learning
