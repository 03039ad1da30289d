// pitch::learning: the episodic environment of the linear learner: its state is a vector of
// real state variables (SI units in the physics tasks) that a TileCoder turns into features,
// and a decision may last any time (semi-Markov: keepaway's HoldBall and PassBall last as long
// as the physics takes). The Trainer runs it with LinearSarsaLambda.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "learning/environment.h"
#include "learning/rng.h"

namespace pitch::learning {

/// The outcome of one decision of a FeatureEnvironment.
struct FeatureStep {
  double reward = 0.0;     ///< reward of the decision
  double duration = 1.0;   ///< how long it lasted (the discount exponent: gamma^duration)
  bool terminal = false;   ///< episode ended in a terminal state (bootstrap 0)
  bool truncated = false;  ///< episode cut off (time limit, fault)
  bool success = false;    ///< the episode's goal was reached (meaningful when it ends)
};

/// An episodic task over real-valued states and finitely many actions.
class FeatureEnvironment {
 public:
  virtual ~FeatureEnvironment() = default;
  /// Length of the state vector.
  virtual int num_variables() const = 0;
  /// Number of actions; actions are 0 .. num_actions()-1.
  virtual std::uint32_t num_actions() const = 0;
  /// Starts an episode and writes the first state into `state` (num_variables() values).
  virtual void reset(Rng& rng, std::span<double> state) = 0;
  /// Applies `action`; writes the next state into `next` (not read when the episode ended).
  virtual FeatureStep step(std::uint32_t action, Rng& rng, std::span<double> next) = 0;
  /// Appends this episode's own metric columns (after it ends, before the next reset).
  virtual void episode_metrics(Metrics& out) const { (void)out; }
  /// Names of the columns episode_metrics() appends.
  virtual std::vector<std::string> metric_names() const { return {}; }
};

}  // namespace pitch::learning
