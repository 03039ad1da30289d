// pitch Python module: the environment table (env_table.h). The environments are the ones the
// run engine's experiments train on (tools/runs/*_experiment.cpp), made without trajectory
// recording: Python reads states, not recorded paths.
#include "tools/python/env_table.h"

#include <array>
#include <string>

#include "agents/ball_finding.h"
#include "agents/confrontation.h"
#include "agents/shoot.h"
#include "learning/gridworld.h"
#include "tools/python/render_state.h"
#include "tools/runs/errors.h"

namespace pitch::python {
namespace {

using worlds::ExperimentKind;

/// What one experiment kind offers Python. A null maker means the kind has no such
/// environment; `elsewhere` then completes the error message (which Python entry point the kind
/// has, or why it has none).
struct EnvironmentEntry {
  ExperimentKind kind;
  SingleAgentEnv (*single)(const worlds::World&) = nullptr;
  MultiAgentEnv (*multi)(const worlds::World&) = nullptr;
  std::unique_ptr<agents::KeepawayEnv> (*keepaway)(const worlds::World&) = nullptr;
  const char* python = "";     ///< the Python entry points of the kind ("" for none)
  const char* elsewhere = "";  ///< e.g. "has several agents: use pitch.parallel_env"
};

SingleAgentEnv gridworld_env(const worlds::World& w) {
  auto env = std::make_unique<learning::Gridworld>(w.gridworld);
  const learning::Gridworld* g = env.get();
  SingleAgentEnv e;
  e.coordinate_sizes = {w.gridworld.rows, w.gridworld.cols};
  e.release_gil = false;  // a table look-up: shorter than releasing and taking the GIL
  e.scene = [g] { return gridworld_scene(*g); };
  e.env = std::move(env);
  return e;
}

SingleAgentEnv ball_finding_env(const worlds::World& w) {
  auto env = std::make_unique<agents::BallFindingEnv>(w.sim, w.ball_finding, 0);
  const agents::BallFindingEnv* b = env.get();
  SingleAgentEnv e;
  const std::int64_t areas = b->grid().num_areas();
  e.coordinate_sizes = {areas, areas};  // agent area, ball area (agents/ball_finding.h)
  e.wheels = env.get();
  e.scene = [b] { return match_scene(b->match(), b->grid().cols, b->grid().rows); };
  e.env = std::move(env);
  return e;
}

SingleAgentEnv shoot_env(const worlds::World& w) {
  auto env = std::make_unique<agents::ShootEnv>(w.sim, w.shoot, 0);
  const agents::ShootEnv* s = env.get();
  SingleAgentEnv e;  // its states (with and without the ball) have no common coordinates
  e.wheels = env.get();
  e.scene = [s] { return match_scene(s->match(), s->grid().cols, s->grid().rows); };
  e.env = std::move(env);
  return e;
}

MultiAgentEnv confrontation_env(const worlds::World& w) {
  auto env = std::make_unique<agents::ConfrontationEnv>(w.sim, w.confrontation);
  const agents::ConfrontationEnv* c = env.get();
  MultiAgentEnv e;
  e.scene = [c] { return match_scene(c->match(), 0, 0); };
  e.env = std::move(env);
  return e;
}

std::unique_ptr<agents::KeepawayEnv> keepaway_env(const worlds::World& w) {
  return std::make_unique<agents::KeepawayEnv>(w.sim, w.keepaway);
}

constexpr auto kTable = std::to_array<EnvironmentEntry>({
    {ExperimentKind::kNone, nullptr, nullptr, nullptr, "",
     "the world has no experiment (no environment)"},
    {ExperimentKind::kGridworld, gridworld_env, nullptr, nullptr, "pitch.make, pitch.VectorEnv",
     "has one agent: use pitch.make"},
    {ExperimentKind::kBallFinding, ball_finding_env, nullptr, nullptr,
     "pitch.make, pitch.VectorEnv", "has one agent: use pitch.make"},
    {ExperimentKind::kShoot, shoot_env, nullptr, nullptr, "pitch.make, pitch.VectorEnv",
     "has one agent: use pitch.make"},
    {ExperimentKind::kConfrontation, nullptr, confrontation_env, nullptr,
     "pitch.parallel_env, pitch.TeamEnv",
     "has several agents: use pitch.parallel_env (or pitch.TeamEnv for the home team)"},
    {ExperimentKind::kKeepaway, nullptr, nullptr, keepaway_env,
     "pitch.KeepawayEnv, pitch.parallel_env",
     "has its own environments: use pitch.KeepawayEnv (pitch.make) or pitch.parallel_env"},
});

static_assert(static_cast<std::size_t>(ExperimentKind::kKeepaway) + 1 == kTable.size(),
              "one entry per experiment kind");

constexpr bool in_kind_order() {
  for (std::size_t i = 0; i < kTable.size(); ++i)
    if (static_cast<std::size_t>(kTable[i].kind) != i) return false;
  return true;
}
static_assert(in_kind_order(), "entries in the order of worlds::ExperimentKind");

/// The entry of `world`'s kind.
const EnvironmentEntry& entry_of(const worlds::World& world) {
  return kTable.at(static_cast<std::size_t>(world.kind));
}

[[noreturn]] void refuse(const worlds::World& world) {
  throw runs::InputError(world.path + ": experiment.kind: " + worlds::kind_name(world.kind) + " " +
                         entry_of(world).elsewhere);
}

}  // namespace

std::vector<EnvironmentSummary> environment_table() {
  std::vector<EnvironmentSummary> rows;
  for (const EnvironmentEntry& e : kTable)
    rows.push_back({worlds::kind_name(e.kind), e.single != nullptr, e.multi != nullptr,
                    e.keepaway != nullptr, e.python, e.elsewhere});
  return rows;
}

SingleAgentEnv make_single_agent_env(const worlds::World& world) {
  const auto make = entry_of(world).single;
  if (!make) refuse(world);
  return make(world);
}

MultiAgentEnv make_multi_agent_env(const worlds::World& world) {
  const auto make = entry_of(world).multi;
  if (!make) refuse(world);
  return make(world);
}

std::unique_ptr<agents::KeepawayEnv> make_keepaway_env(const worlds::World& world) {
  const auto make = entry_of(world).keepaway;
  if (!make) refuse(world);
  return make(world);
}

}  // namespace pitch::python
