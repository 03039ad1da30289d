// pitch Python module, the keepaway core for pitch's keepaway Gymnasium environment: one
// agents::KeepawayEnv of a loaded keepaway world (the keeper with the ball is the agent and
// chooses HoldBall or PassBall(k); the other keepers and the takers play the study's fixed
// policies) with its Rng and the Gymnasium episode bookkeeping. No Python here.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agents/keepaway.h"
#include "learning/feature_environment.h"
#include "learning/rng.h"
#include "worlds/world.h"

namespace pitch::python {

/// What a keepaway observation is.
enum class KeepawayObservation : std::uint8_t {
  kNormalised,  ///< the state variables in [0, 1]: distances / the region's diagonal (clamped
                ///< at 1), angles / pi
  kRaw          ///< the state variables in SI units (m, rad), clamped to their bounds
};

/// "normalised" or "raw" (none: "normalised"); std::invalid_argument for anything else.
KeepawayObservation keepaway_observation(const std::optional<std::string>& name);

/// One keepaway environment with its Rng. Not thread-safe.
class KeepawayCore {
 public:
  /// The keepaway environment of `world` (make_keepaway_env); runs::InputError for another
  /// kind. `seed` seeds the
  /// first reset() without a seed of its own.
  KeepawayCore(const worlds::World& world, std::uint64_t seed, KeepawayObservation observation);

  /// Starts an episode (a seed restarts the Rng: the same seed repeats the episode under the
  /// same actions); writes the observation (num_variables() floats) into out.
  void reset(std::optional<std::uint64_t> seed, float* out);
  /// One decision of the keeper with the ball (0 HoldBall, k PassBall to the k-th nearest
  /// teammate), then the physics until the next decision or the end; writes the next
  /// observation into out (an ended episode's: the state of its last decision).
  /// std::invalid_argument for an action out of range, std::logic_error before reset or after the
  /// episode ended.
  learning::FeatureStep step(std::int64_t action, float* out);
  /// The action a benchmark policy ("random", "hold" or "hand_coded") takes now;
  /// std::invalid_argument for another name, std::logic_error when no episode runs.
  std::uint32_t benchmark_action(const std::string& policy);

  /// Number of state variables (13 for 3 v 2).
  int num_variables() const { return env_->num_variables(); }
  /// Number of actions (the keepers: hold and a pass to each teammate).
  std::uint32_t num_actions() const { return env_->num_actions(); }
  /// The observation kind.
  KeepawayObservation observation() const { return observation_; }
  /// The observation's bounds (num_variables() floats each).
  void observation_bounds(float* low, float* high) const;
  /// The names of the state variables, in order ("dist_K1_C", ..., "ang_K2").
  std::vector<std::string> variable_names() const;
  /// Whether the current episode ended (or none started).
  bool needs_reset() const { return needs_reset_; }
  /// The environment.
  const agents::KeepawayEnv& env() const { return *env_; }
  /// The world.
  const worlds::World& world() const { return world_; }
  /// The episode's metrics (KeepawayEnv::episode_metrics).
  learning::Metrics episode_metrics() const;

 private:
  void observe(float* out) const;

  worlds::World world_;
  std::unique_ptr<agents::KeepawayEnv> env_;
  KeepawayObservation observation_;
  std::vector<double> state_;
  std::vector<float> high_;  ///< the bound of each state variable, SI
  learning::Rng rng_;
  std::uint64_t default_seed_ = 0;
  bool seeded_ = false;
  bool needs_reset_ = true;
};

}  // namespace pitch::python
