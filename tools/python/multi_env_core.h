// pitch Python module, the multi-agent environment core for pitch.parallel_env: team play's
// learning::MultiAgentEnvironment of a loaded world (every learning robot an agent: home_0..,
// and away_0.. head to head) with its Rng, under PettingZoo's episode rules. No Python here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "learning/multi_agent_environment.h"
#include "learning/rng.h"
#include "render/scene.h"
#include "tools/python/env_table.h"
#include "worlds/world.h"

namespace pitch::python {

/// One multi-agent environment with its Rng.
class MultiEnvCore {
 public:
  /// The multi-agent environment of `world` (make_multi_agent_env: team play); runs::InputError
  /// for another kind. `seed` seeds the
  /// first reset() without a seed of its own.
  MultiEnvCore(const worlds::World& world, std::uint64_t seed);

  /// Starts an episode (a seed restarts the Rng); returns every agent's observation.
  const std::vector<std::uint32_t>& reset(std::optional<std::uint64_t> seed);
  /// One decision epoch, actions in agent order; std::invalid_argument for an action out of
  /// range, std::logic_error before reset or after the episode ended.
  const std::vector<learning::Step>& step(const std::vector<std::int64_t>& actions);

  /// Agent names in order: home_<k> for team 0's k-th agent, away_<k> for team 1's.
  const std::vector<std::string>& names() const { return names_; }
  std::uint32_t num_states() const { return made_.env->num_states(); }
  std::uint32_t num_actions() const { return made_.env->num_actions(); }
  bool needs_reset() const { return needs_reset_; }
  /// The environment.
  const learning::MultiAgentEnvironment& env() const { return *made_.env; }
  /// The current state, drawn.
  render::Scene scene() const { return made_.scene(); }
  /// The episode's metrics once it ended.
  learning::Metrics episode_metrics() const;

 private:
  MultiAgentEnv made_;
  std::vector<std::string> names_;
  learning::Rng rng_;
  std::uint64_t default_seed_ = 0;
  bool seeded_ = false;
  bool needs_reset_ = true;
  std::vector<std::uint32_t> states_;
  std::vector<std::uint32_t> actions_;
  std::vector<learning::Step> steps_;
};

}  // namespace pitch::python
