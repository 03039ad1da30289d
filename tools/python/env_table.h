// pitch Python module, the environment table: for every experiment kind, the environments the
// Python module makes of its worlds -- the single-agent one (pitch.make, pitch.Env,
// pitch.VectorEnv), team play's multi-agent one (pitch.parallel_env, pitch.TeamEnv), keepaway's
// (pitch.KeepawayEnv and its parallel env) -- each with how it is drawn, or why the kind has none.
// One entry per kind, in the order of the kinds; env_table.cpp holds the table and is the only file
// of tools/python that names an experiment kind.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/keepaway.h"
#include "agents/wheel_control.h"
#include "learning/environment.h"
#include "learning/multi_agent_environment.h"
#include "render/scene.h"
#include "worlds/world.h"

namespace pitch::python {

/// A single-agent environment of a world, with what the bindings need to know of its kind.
struct SingleAgentEnv {
  std::unique_ptr<learning::Environment> env;
  agents::WheelControl* wheels = nullptr;      ///< env as WheelControl; null: no continuous mode
  std::vector<std::int64_t> coordinate_sizes;  ///< the state index's digits; empty: none
  /// Whether a step is long enough (physics) to be worth releasing the GIL for.
  bool release_gil = true;
  std::function<render::Scene()> scene;  ///< env's current state, drawn
};

/// A multi-agent (team-play) environment of a world and how it is drawn.
struct MultiAgentEnv {
  std::unique_ptr<learning::MultiAgentEnvironment> env;
  std::function<render::Scene()> scene;
};

/// What one experiment kind offers Python, as `_pitch.environment_table()` lists it: whether it
/// has each environment and, when it has none, where its error message sends the user.
struct EnvironmentSummary {
  std::string kind;  ///< experiment.kind (worlds::kind_name)
  bool single_agent = false;
  bool multi_agent = false;
  bool keepaway = false;
  std::string python;     ///< the Python entry points of the kind ("" for none)
  std::string elsewhere;  ///< e.g. "has several agents: use pitch.parallel_env"
};

/// Every kind's entry, in the order of the kinds (runs::experiment_kinds()).
std::vector<EnvironmentSummary> environment_table();

/// The single-agent environment of `world`; runs::InputError naming the world file and
/// experiment.kind for a kind without one.
SingleAgentEnv make_single_agent_env(const worlds::World& world);
/// The multi-agent environment of `world`; runs::InputError as above.
MultiAgentEnv make_multi_agent_env(const worlds::World& world);
/// The keepaway environment of `world`; runs::InputError as above.
std::unique_ptr<agents::KeepawayEnv> make_keepaway_env(const worlds::World& world);

}  // namespace pitch::python
