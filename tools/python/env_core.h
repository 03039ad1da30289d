// pitch Python module, the environment core: one single-agent environment of a loaded world
// (the experiment kind's own environment, built by its pitch::runs Experiment factory) with
// the Rng it draws from and the Gymnasium episode bookkeeping. No Python here: the single env
// and the vector env (which steps many of them on threads without the GIL) share it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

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

/// One single-agent environment with its Rng. Not thread-safe; distinct cores are independent.
class EnvCore {
 public:
  /// The world's environment (runs::make_experiment(world).factory()); runs::InputError for a
  /// world whose kind has no single-agent environment. `seed` seeds the first reset() without
  /// a seed of its own.
  EnvCore(const worlds::World& world, std::uint64_t seed);

  /// Starts an episode; with a seed, the Rng restarts from it (Rng(seed) itself: no derived
  /// stream, a Python seed seeds nothing else; the same seed repeats the episode exactly).
  /// Returns the initial observation.
  std::uint32_t reset(std::optional<std::uint64_t> seed);
  /// One decision; std::invalid_argument for an action out of range, std::logic_error before
  /// the first reset or after the episode ended.
  StepResult step(std::int64_t action);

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
  worlds::World world_;
  std::unique_ptr<learning::Environment> env_;
  learning::Rng rng_;
  std::uint64_t default_seed_ = 0;
  bool seeded_ = false;
  bool needs_reset_ = true;
  std::uint32_t obs_ = 0;
  std::uint64_t episode_steps_ = 0;
};

}  // namespace pitch::python
