// pitch Python module, the environment core: one single-agent environment of a loaded world
// (the experiment kind's own environment, built by its pitch::runs Experiment factory) with
// the Rng it draws from and the Gymnasium episode bookkeeping, in the discrete mode (state
// index, macro-actions) or the continuous mode (agents::WheelControl: poses and velocities,
// wheel speeds). No Python here: the single env and the vector env (which steps many of them
// on threads without the GIL) share it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "agents/wheel_control.h"
#include "learning/environment.h"
#include "learning/rng.h"
#include "worlds/world.h"

namespace pitch::python {

/// Result of one step as Gymnasium sees it.
struct StepResult {
  std::uint32_t obs = 0;
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  bool success = false;
};

/// Observation and action mode.
enum class Mode : std::uint8_t {
  kDiscrete,   ///< the state index and the macro-actions (the paper's)
  kContinuous  ///< float32 poses and velocities; two wheel speeds held for physics_steps steps
};

/// How an environment is driven.
struct EnvOptions {
  Mode mode = Mode::kDiscrete;
  int physics_steps = 0;  ///< continuous: physics steps per decision (0: the world's default)
};

/// The options of the Python arguments mode ("discrete" / "continuous") and steps_per_action
/// (none: the world's default; else at least 1, continuous only); std::invalid_argument for
/// anything else.
EnvOptions env_options(const std::string& mode, std::optional<int> steps_per_action);

/// One single-agent environment with its Rng. Not thread-safe; distinct cores are independent.
class EnvCore {
 public:
  /// The world's environment (runs::make_experiment(world).factory()); runs::InputError for a
  /// world whose kind has no single-agent environment, std::invalid_argument for the continuous
  /// mode of a kind without it (the gridworlds) or physics_steps < 0 (or set in the discrete
  /// mode). `seed` seeds the first reset() without a seed of its own.
  EnvCore(const worlds::World& world, std::uint64_t seed, const EnvOptions& options = {});

  /// Starts an episode; with a seed, the Rng restarts from it (Rng(seed) itself: no derived
  /// stream, a Python seed seeds nothing else; the same seed repeats the episode exactly).
  /// Returns the initial observation.
  std::uint32_t reset(std::optional<std::uint64_t> seed);
  /// One decision; std::invalid_argument for an action out of range, std::logic_error before
  /// the first reset or after the episode ended.
  StepResult step(std::int64_t action);
  /// Continuous mode: one decision of wheel speeds (m/s) for physics_steps() physics steps;
  /// std::invalid_argument for a speed that is not finite or outside +-max_wheel_speed() (as a
  /// float32 bound), std::logic_error as step(). StepResult::obs is the state index.
  StepResult step_wheels(double left, double right);

  /// The mode.
  Mode mode() const { return mode_; }
  /// Continuous mode: observation length, observation (observation_size() floats), bounds,
  /// the action bound (the learning robot's max_wheel_speed, m/s) and physics steps per decision.
  /// std::invalid_argument in the discrete mode.
  int observation_size() const { return wheels().observation_size(); }
  void observe(float* out) const { wheels().observe(out); }
  void observation_bounds(float* low, float* high) const;
  double max_wheel_speed() const { return wheels().max_wheel_speed(); }
  int physics_steps() const {
    (void)wheels();
    return physics_steps_;
  }

  /// Number of observations (states).
  std::uint32_t num_states() const { return env_->num_states(); }
  /// Number of actions.
  std::uint32_t num_actions() const { return env_->num_actions(); }
  /// Whether the current episode ended (or none started).
  bool needs_reset() const { return needs_reset_; }
  /// Decisions of the current episode.
  std::uint64_t episode_steps() const { return episode_steps_; }
  /// The environment.
  const learning::Environment& env() const { return *env_; }
  /// The world.
  const worlds::World& world() const { return world_; }
  /// The episode's metrics (learning::Environment::episode_metrics) once it ended.
  learning::Metrics episode_metrics() const;

 private:
  void check_running() const;
  const agents::WheelControl& wheels() const;
  StepResult finish(const learning::Step& s);

  worlds::World world_;
  std::unique_ptr<learning::Environment> env_;
  Mode mode_ = Mode::kDiscrete;
  agents::WheelControl* wheels_ = nullptr;  ///< env_ as WheelControl in the continuous mode
  int physics_steps_ = 0;
  float wheel_bound_ = 0.0f;
  learning::Rng rng_;
  std::uint64_t default_seed_ = 0;
  bool seeded_ = false;
  bool needs_reset_ = true;
  std::uint32_t obs_ = 0;
  std::uint64_t episode_steps_ = 0;
};

}  // namespace pitch::python
