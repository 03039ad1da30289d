// Checks of a whole world that need more than one section (the experiment and the learner), made
// at load with the key's mark, so that nothing the environments or the trainer would refuse later
// reaches train time: the table size against learning.max_table_mb, the ball-finding state index,
// the ball-finding start positions, and the environments' own validators as a backstop.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/area_grid.h"
#include "agents/confrontation.h"
#include "agents/goalkeeper.h"
#include "agents/grid_action.h"
#include "agents/keepaway.h"
#include "agents/possession_state.h"
#include "agents/shoot_actions.h"
#include "learning/gridworld.h"
#include "learning/tabular_features.h"
#include "learning/trainer.h"
#include "sim/field.h"
#include "worlds/learner_config.h"
#include "worlds/section_readers.h"

namespace pitch::worlds {
namespace {

// The ball-finding environment's free space between a random ball and the robot
// (agents/ball_finding.cpp, kPlacementClearance).
constexpr double kPlacementClearance = 0.01;
// The (agent area, ball area) state is a 32-bit index: areas^2 <= 2^32 - 1.
constexpr std::uint64_t kMaxAreas = 65535;

/// The value at a key path of the tree, or nullptr.
const Value* at_path(const Value& tree, std::initializer_list<std::string_view> keys) {
  const Value* v = &tree;
  for (std::string_view k : keys) {
    if (!v->is_map()) return nullptr;
    v = v->find(k);
    if (!v) return nullptr;
  }
  return v;
}

/// Where to blame a problem: the first key present of `candidates` (path, keys), else `fallback`.
struct Blame {
  Mark mark;
  std::string path;
};
Blame blame(const Value& tree,
            std::initializer_list<std::pair<const char*, std::initializer_list<std::string_view>>>
                candidates,
            const Blame& fallback) {
  for (const auto& [path, keys] : candidates)
    if (const Value* v = at_path(tree, keys)) return {v->mark, path};
  return fallback;
}

std::string mib(std::uint64_t bytes) {
  return std::to_string((bytes + (std::uint64_t{1} << 20) - 1) >> 20) + " MiB";
}

/// The learner's table dimensions for the experiment (0 states: none).
struct TableShape {
  std::uint64_t states = 0;
  std::uint64_t actions = 0;
  std::string grid;  ///< "40 x 40 grid" / "7 x 10 gridworld"
};

std::uint64_t areas_of(const agents::GridDef& g) {
  return static_cast<std::uint64_t>(g.cols) * static_cast<std::uint64_t>(g.rows) + 2;
}

std::string grid_text(const agents::GridDef& g) {
  return std::to_string(g.cols) + " x " + std::to_string(g.rows) + " grid";
}

TableShape table_shape(const World& w) {
  TableShape t;
  switch (w.kind) {
    case ExperimentKind::kNone:
    case ExperimentKind::kKeepaway:  // no table: tile-coded weights (experiment.tiles)
      break;
    case ExperimentKind::kGridworld:
      t.states = static_cast<std::uint64_t>(w.gridworld.rows) *
                 static_cast<std::uint64_t>(w.gridworld.cols);
      t.actions = 4;
      t.grid = std::to_string(w.gridworld.rows) + " x " + std::to_string(w.gridworld.cols) +
               " gridworld";
      break;
    case ExperimentKind::kBallFinding: {
      const std::uint64_t a = areas_of(w.ball_finding.grid);
      t.states = a * a;
      t.actions = agents::kNumGridActions;
      t.grid = grid_text(w.ball_finding.grid);
      break;
    }
    case ExperimentKind::kShoot: {
      const std::uint64_t a = areas_of(w.shoot.grid);
      t.states =
          a * a + (w.shoot.buckets.angle_deg.size() + 1) * (w.shoot.buckets.distance_cm.size() + 1);
      t.actions = agents::kNumGridActions;
      t.grid = grid_text(w.shoot.grid);
      break;
    }
    case ExperimentKind::kConfrontation: {
      const std::uint64_t a = areas_of(w.confrontation.grid);
      t.states = a * a * 4 *
                 static_cast<std::uint64_t>(
                     agents::confrontation_roles(w.confrontation.team_size));  // as the env's
      t.actions = agents::kNumGridActions;
      t.grid = grid_text(w.confrontation.grid);
      break;
    }
  }
  return t;
}

/// Whether the world's learner is sarsa-lambda over team play's continuous features
/// (agents/team_features.h; issue 24).
bool team_features(const World& w) {
  return w.kind == ExperimentKind::kConfrontation &&
         w.learning.algo == learning::Algorithm::SarsaLambda;
}

/// Whether the world's learner is sarsa-lambda over the unit tiles of a tabular kind.
bool unit_tiles(const World& w) {
  return w.learning.algo == learning::Algorithm::SarsaLambda &&
         (w.kind == ExperimentKind::kGridworld || w.kind == ExperimentKind::kBallFinding);
}

/// A dense table is allocated whole at the start of training: it must fit max_table_mb (the
/// unit-tile actor of sarsa-lambda: its weights, traces and float Q table together).
void check_table_size(const World& w, const Value& tree) {
  const TableShape t = table_shape(w);
  const bool linear = unit_tiles(w);
  if (t.states == 0 || (w.learning.table != learning::TableKind::Dense && !linear)) return;
  // states <= 2^41 and actions <= 5: no overflow.
  const std::uint64_t bytes = linear ? learning::unit_tile_bytes(t.states, t.actions)
                                     : t.states * t.actions * sizeof(float);
  const std::uint64_t limit = static_cast<std::uint64_t>(w.learning.max_table_mb) << 20;
  if (bytes <= limit) return;
  const Value* experiment = at_path(tree, {"experiment"});
  const Blame where = blame(tree,
                            {{"experiment.grid", {"experiment", "grid"}},
                             {"experiment.rows", {"experiment", "rows"}},
                             {"learning.max_table_mb", {"learning", "max_table_mb"}}},
                            {experiment ? experiment->mark : tree.mark, "experiment"});
  throw ConfigError(
      where.mark, where.path,
      "a " + t.grid + " has " + std::to_string(t.states) + " states x " +
          std::to_string(t.actions) + " actions: its " +
          (linear ? "sarsa-lambda weights and traces (doubles) and Q table (floats) need "
                  : "dense Q table needs ") +
          std::to_string(bytes) + " bytes (" + mib(bytes) + "), over learning.max_table_mb = " +
          std::to_string(w.learning.max_table_mb) + " MiB (use a smaller grid, a larger " +
          (linear ? "max_table_mb or a tabular algorithm with table: sparse)"
                  : "max_table_mb or table: sparse)"));
}

/// What the unit-tile actor cannot do, refused at the key: alpha 1/n (it keeps no visit
/// counts) and a tile index over 32 bits.
void check_unit_tiles(const World& w, const Value& tree) {
  if (!unit_tiles(w)) return;
  if (w.learning.alpha.decay == learning::ScheduleDecay::Visits) {
    const Blame b =
        blame(tree, {{"learning.alpha", {"learning", "alpha"}}}, {tree.mark, "learning.alpha"});
    throw ConfigError(b.mark, b.path,
                      "sarsa-lambda keeps no visit counts: alpha 'visits' (1/n) is for the "
                      "tabular algorithms (give a number or {start, end, decay, episodes})");
  }
  const TableShape t = table_shape(w);
  if (t.states * t.actions > 0xFFFFFFFFULL) {
    const Blame b = blame(
        tree,
        {{"experiment.grid", {"experiment", "grid"}}, {"experiment.rows", {"experiment", "rows"}}},
        {tree.mark, "experiment"});
    throw ConfigError(b.mark, b.path,
                      "a " + t.grid + " has " + std::to_string(t.states) + " states x " +
                          std::to_string(t.actions) +
                          " actions: over the 32-bit tile index of sarsa-lambda's unit tiles");
  }
}

/// What the linear team learners cannot do: alpha 1/n (they keep no visit counts).
void check_team_features(const World& w, const Value& tree) {
  if (!team_features(w) || w.learning.alpha.decay != learning::ScheduleDecay::Visits) return;
  const Blame b =
      blame(tree, {{"learning.alpha", {"learning", "alpha"}}}, {tree.mark, "learning.alpha"});
  throw ConfigError(b.mark, b.path,
                    "sarsa-lambda keeps no visit counts: alpha 'visits' (1/n) is for the "
                    "tabular algorithms (give a number or {start, end, decay, episodes})");
}

/// What BallFindingEnv refuses at construction or at its first reset, refused here with marks.
void check_ball_finding(const World& w, const Value& tree) {
  const agents::BallFindingDef& d = w.ball_finding;
  const Value* experiment = at_path(tree, {"experiment"});
  const Blame grid_blame = blame(tree, {{"experiment.grid", {"experiment", "grid"}}},
                                 {experiment ? experiment->mark : tree.mark, "experiment.grid"});
  const std::uint64_t areas = areas_of(d.grid);
  if (areas > kMaxAreas)
    throw ConfigError(grid_blame.mark, grid_blame.path,
                      std::to_string(d.grid.cols) + " x " + std::to_string(d.grid.rows) +
                          " cells + 2 goals = " + std::to_string(areas) + " areas, over the " +
                          std::to_string(kMaxAreas) +
                          " areas of the 32-bit (agent area, ball area) state index "
                          "(cols x rows <= " +
                          std::to_string(kMaxAreas - 2) + ")");
  agents::AreaGrid grid;
  try {
    grid = agents::make_area_grid(w.sim.field, d.grid);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(grid_blame.mark, grid_blame.path, e.what());
  }
  const Blame start_blame =
      blame(tree, {{"experiment.agent.start", {"experiment", "agent", "start"}}}, grid_blame);
  const Blame ball_blame =
      blame(tree, {{"experiment.ball.position", {"experiment", "ball", "position"}}}, grid_blame);
  const auto cell_text = [&](int area) {
    return "cell [col " + std::to_string(agents::area_col(grid, area)) + ", row " +
           std::to_string(agents::area_row(grid, area)) + "] of the " + grid_text(d.grid);
  };
  if (grid.num_cells() < 2 && (d.agent_random || d.ball_random)) {
    const Blame& b = d.ball_random ? ball_blame : start_blame;
    throw ConfigError(b.mark, b.path,
                      "random: a 1 x 1 grid has no second area, and the agent and the ball must "
                      "start in different areas");
  }
  if (!d.agent_random && !d.ball_random) {
    const int agent = agents::area_of(grid, d.agent_start.position());
    const int ball = agents::area_of(grid, d.ball_position);
    if (agent == ball) {
      const Blame& b = at_path(tree, {"experiment", "ball", "position"}) ? ball_blame : start_blame;
      throw ConfigError(b.mark, b.path,
                        "the agent and the ball start in the same area (" + cell_text(ball) +
                            "): every episode would be over before it began");
    }
  }
  if (d.agent_random && !d.ball_random) {
    // The environment draws cell centres until one is in another area than the ball and clear
    // of it: there must be such a cell.
    const double reach = w.sim.teams[0].robots[0].size * std::sqrt(0.5);
    const double clear = reach + w.sim.ball.radius + kPlacementClearance;
    const int ball = agents::area_of(grid, d.ball_position);
    bool free = false;
    for (int c = 0; c < grid.num_cells() && !free; ++c) {
      const sim::Vec2 centre = agents::area_centre(grid, c);
      free = agents::area_of(grid, centre) != ball && (d.ball_position - centre).norm() > clear;
    }
    if (!free)
      throw ConfigError(start_blame.mark, start_blame.path,
                        "random: no cell centre of the " + grid_text(d.grid) +
                            " is in another area than the ball and clear of it");
  }
}

/// Runs an environment's own validator; its std::invalid_argument becomes a located error.
template <class F>
void backstop(const Value& tree, const char* section, F&& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    const Value* v = at_path(tree, {section});
    throw ConfigError(v ? v->mark : tree.mark, section, e.what());
  }
}

/// Keepaway: the region inside the field, and the linear learner (the only one with features).
void check_keepaway(const World& w, const Value& tree) {
  const agents::KeepawayDef& d = w.keepaway;
  const Value* experiment = at_path(tree, {"experiment"});
  const Mark here = experiment ? experiment->mark : tree.mark;
  if (d.keepers < 2 || d.takers != d.keepers - 1) {
    const Blame b =
        blame(tree, {{"teams.away", {"teams", "away"}}, {"teams", {"teams"}}}, {here, "teams"});
    throw ConfigError(b.mark, b.path,
                      "keepaway is N v N-1 with N >= 2 (home robots keep, away robots take): " +
                          std::to_string(d.keepers) + " home and " + std::to_string(d.takers) +
                          " away robots");
  }
  // Kickers are the experiment's: keepers kick passes at pass_speed, takers never kick.
  if (const Value* v = at_path(tree, {"robot", "kicker"}))
    throw ConfigError(v->mark, "robot.kicker",
                      "not used by kind 'keepaway' (the keepers' kickers give passes "
                      "experiment.pass_speed; takers do not kick)");
  const char* team_names[2] = {"home", "away"};
  for (int t = 0; t < 2; ++t) {
    const Value* robots = at_path(tree, {"teams", team_names[t], "robots"});
    if (robots == nullptr || !robots->is_seq()) continue;
    for (std::size_t i = 0; i < robots->seq.size(); ++i) {
      const Value& r = robots->seq[i];
      const std::string path =
          std::string("teams.") + team_names[t] + ".robots." + std::to_string(i);
      if (r.is_map() && r.index_of("kicker") >= 0)
        throw ConfigError(r.map[static_cast<std::size_t>(r.index_of("kicker"))].second.mark,
                          path + ".kicker",
                          "not used by kind 'keepaway' (the keepers' kickers give passes "
                          "experiment.pass_speed; takers do not kick)");
      const sim::RobotDef& def = w.sim.teams[static_cast<std::size_t>(t)].robots[i];
      const sim::Vec2 p = def.start.position() - d.centre;
      if (std::abs(p.x) > d.region / 2 || std::abs(p.y) > d.region / 2)
        throw ConfigError(r.mark, path + ".start",
                          "keepaway robots start inside the region (centre [" +
                              std::to_string(d.centre.x) + ", " + std::to_string(d.centre.y) +
                              "], side " + std::to_string(d.region) + " m)");
    }
  }
  const double h = d.region / 2;
  if (!sim::inside_field(w.sim.field, {d.centre.x - h, d.centre.y - h}) ||
      !sim::inside_field(w.sim.field, {d.centre.x + h, d.centre.y + h})) {
    const Blame b = blame(tree,
                          {{"experiment.region", {"experiment", "region"}},
                           {"experiment.centre", {"experiment", "centre"}}},
                          {here, "experiment.region"});
    throw ConfigError(b.mark, b.path,
                      "the " + std::to_string(d.region) + " m region does not fit the " +
                          std::to_string(w.sim.field.length) + " x " +
                          std::to_string(w.sim.field.width) + " m field");
  }
  if (!(d.start_jitter < d.region / 4)) {
    // Blamed on the key that gave it, in whichever file or --set it came from.
    const Blame b = blame(tree,
                          {{"experiment.start_jitter", {"experiment", "start_jitter"}},
                           {"experiment.region", {"experiment", "region"}}},
                          {here, "experiment.start_jitter"});
    throw ConfigError(b.mark, b.path,
                      "start_jitter " + std::to_string(d.start_jitter) +
                          " m is not below a quarter of the " + std::to_string(d.region) +
                          " m region (robots would start outside it)");
  }
  backstop(tree, "experiment", [&] { agents::validate(d); });
  if (w.learning.algo != learning::Algorithm::SarsaLambda) {
    const Blame b =
        blame(tree, {{"learning.algo", {"learning", "algo"}}}, {tree.mark, "learning.algo"});
    throw ConfigError(b.mark, b.path,
                      "not used by kind 'keepaway' (its state is real-valued: it learns with "
                      "sarsa-lambda over tile coding, not with the table of " +
                          std::string(learning::to_string(w.learning.algo)) + ")");
  }
  if (w.learning.alpha.decay == learning::ScheduleDecay::Visits) {
    const Blame b =
        blame(tree, {{"learning.alpha", {"learning", "alpha"}}}, {tree.mark, "learning.alpha"});
    throw ConfigError(b.mark, b.path,
                      "keepaway's sarsa-lambda keeps no visit counts: alpha 'visits' (1/n) is for "
                      "the tabular algorithms (give a number or {start, end, decay, episodes})");
  }
}

}  // namespace

void check_experiment(const World& w, const Value& tree) {
  check_table_size(w, tree);
  check_unit_tiles(w, tree);
  switch (w.kind) {
    case ExperimentKind::kNone:
      break;
    case ExperimentKind::kGridworld:
      backstop(tree, "experiment", [&] { learning::validate(w.gridworld); });
      break;
    case ExperimentKind::kBallFinding:
      check_ball_finding(w, tree);
      break;
    case ExperimentKind::kShoot:
      backstop(tree, "experiment", [&] {
        agents::validate(w.shoot.buckets);
        agents::validate(w.shoot.keeper);
        agents::validate(w.shoot.actions);
      });
      break;
    case ExperimentKind::kConfrontation:  // every algorithm trains team play (one loop)
      backstop(tree, "experiment", [&] { agents::validate(w.confrontation); });
      check_team_features(w, tree);
      break;
    case ExperimentKind::kKeepaway:
      check_keepaway(w, tree);
      break;
  }
  if (w.kind != ExperimentKind::kKeepaway) {
    const bool opponent = w.kind == ExperimentKind::kConfrontation &&
                          w.confrontation.opponent_learns &&
                          w.confrontation.opponent_algo == learning::Algorithm::SarsaLambda &&
                          w.learning.algo != learning::Algorithm::SarsaLambda;
    if ((w.learning.algo == learning::Algorithm::SarsaLambda && !unit_tiles(w) &&
         !team_features(w)) ||
        opponent) {
      const Blame b =
          opponent ? blame(tree, {{"experiment.opponent.algo", {"experiment", "opponent", "algo"}}},
                           {tree.mark, "experiment.opponent.algo"})
                   : blame(tree, {{"learning.algo", {"learning", "algo"}}},
                           {tree.mark, "learning.algo"});
      throw ConfigError(b.mark, b.path,
                        opponent ? "head to head, sarsa-lambda (linear learners over team "
                                   "features) needs learning.algo sarsa-lambda too"
                                 : "sarsa-lambda learns over tile-coded state variables: kinds "
                                   "'keepaway' and 'confrontation' (real variables) and kinds "
                                   "'gridworld' and 'ball_finding' (the state index over unit "
                                   "tiles) have them; kind '" +
                                       std::string(kind_name(w.kind)) + "' learns tables");
    }
  }
  backstop(tree, "learning", [&] { learning::validate(to_learner_config(w.learning)); });
}

}  // namespace pitch::worlds
