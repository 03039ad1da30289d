// pitch Python module, the environment core: one single-agent environment of a loaded world
// (the experiment kind's own environment, made by the environment table, env_table.h) with
// the Rng it draws from and the Gymnasium episode bookkeeping, in the discrete mode (state
// index, macro-actions) or the continuous mode (agents::WheelControl: poses and velocities,
// wheel speeds). No Python here: the single env and the vector env (which steps many of them
// on threads without the GIL) share it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agents/wheel_control.h"
#include "learning/environment.h"
#include "learning/rng.h"
#include "render/scene.h"
#include "tools/python/env_table.h"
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

/// What an observation is.
enum class Observation : std::uint8_t {
  kIndex,        ///< discrete: the state index (tabular learners)
  kCoordinates,  ///< discrete: the state index as coordinates (MultiDiscrete(coordinate_sizes))
  kWorld,        ///< continuous: poses and velocities in world coordinates, SI units
  kEgocentric    ///< continuous: the match in the robot's frame, normalised (egocentric.h)
};

/// "index", "coordinates", "world" or "egocentric".
const char* observation_name(Observation o);

/// How an environment is driven.
struct EnvOptions {
  Mode mode = Mode::kDiscrete;
  Observation observation = Observation::kIndex;
  int physics_steps = 0;  ///< continuous: physics steps per decision (0: the world's default)
};

/// The options of the Python arguments mode ("discrete" / "continuous"), observation ("index"
/// or "coordinates" for the discrete mode, "world" or "egocentric" for the continuous one; none:
/// "index" / "egocentric") and steps_per_action (none: the world's default; else at least 1,
/// continuous only); std::invalid_argument for anything else.
EnvOptions env_options(const std::string& mode, const std::optional<std::string>& observation,
                       std::optional<int> steps_per_action);

/// One single-agent environment with its Rng. Not thread-safe; distinct cores are independent.
class EnvCore {
 public:
  /// The world's environment (make_single_agent_env); runs::InputError for a world whose kind
  /// has no single-agent environment, std::invalid_argument for the continuous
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
  /// Continuous mode: one decision of wheel speeds as fractions of max_wheel_speed() (the
  /// action Box(-1, 1, (2,))) for physics_steps() physics steps; std::invalid_argument for a
  /// value that is not finite or outside [-1, 1], std::logic_error as step(). StepResult::obs
  /// is the state index.
  StepResult step_wheels(double left, double right);

  /// The mode.
  Mode mode() const { return mode_; }
  /// The observation kind.
  Observation observation() const { return observation_; }
  /// Continuous mode: observation length, observation (observation_size() floats), its finite
  /// bounds, the action scale (the learning robot's max_wheel_speed, m/s) and physics steps per
  /// decision. std::invalid_argument in the discrete mode.
  int observation_size() const;
  void observe(float* out) const;
  void observation_bounds(float* low, float* high) const;
  double max_wheel_speed() const { return wheels().max_wheel_speed(); }
  int physics_steps() const {
    (void)wheels();
    return physics_steps_;
  }

  /// The sizes of the coordinates of a state index (their product is num_states()): ball
  /// finding [agent area, ball area], the gridworlds [row, col]; empty for a kind without them.
  const std::vector<std::int64_t>& coordinate_sizes() const { return made_.coordinate_sizes; }
  /// The coordinates of state index `state` (coordinate_sizes().size() values) into out.
  void coordinates(std::uint32_t state, std::int64_t* out) const;

  /// Number of observations (states).
  std::uint32_t num_states() const { return made_.env->num_states(); }
  /// Number of actions.
  std::uint32_t num_actions() const { return made_.env->num_actions(); }
  /// Whether a step is long enough to release the GIL for (the physics kinds).
  bool release_gil() const { return made_.release_gil; }
  /// The current state, drawn.
  render::Scene scene() const { return made_.scene(); }
  /// Whether the current episode ended (or none started).
  bool needs_reset() const { return needs_reset_; }
  /// Decisions of the current episode.
  std::uint64_t episode_steps() const { return episode_steps_; }
  /// The environment.
  const learning::Environment& env() const { return *made_.env; }
  /// The world.
  const worlds::World& world() const { return world_; }
  /// The episode's metrics (learning::Environment::episode_metrics) once it ended.
  learning::Metrics episode_metrics() const;

 private:
  void check_running() const;
  const agents::WheelControl& wheels() const;
  StepResult finish(const learning::Step& s);

  worlds::World world_;
  SingleAgentEnv made_;
  Mode mode_ = Mode::kDiscrete;
  Observation observation_ = Observation::kIndex;
  agents::WheelControl* wheels_ = nullptr;  ///< made_.wheels in the continuous mode
  int physics_steps_ = 0;
  double wheel_bound_ = 0.0;
  learning::Rng rng_;
  std::uint64_t default_seed_ = 0;
  bool seeded_ = false;
  bool needs_reset_ = true;
  std::uint32_t obs_ = 0;
  std::uint64_t episode_steps_ = 0;
};

}  // namespace pitch::python
