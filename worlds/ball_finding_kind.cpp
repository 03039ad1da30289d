// Kind ball_finding in worlds/: its reader's entry, its table, its checks (the state index and the
// start positions, as BallFindingEnv would refuse them), the keys it refuses, its summary.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "agents/area_grid.h"
#include "agents/grid_action.h"
#include "worlds/check_helpers.h"
#include "worlds/kind_parts.h"
#include "worlds/section_readers.h"

namespace pitch::worlds {
namespace {

// The ball-finding environment's free space between a random ball and the robot
// (agents/ball_finding.cpp, kPlacementClearance).
constexpr double kPlacementClearance = 0.01;
// The (agent area, ball area) state is a 32-bit index: areas^2 <= 2^32 - 1.
constexpr std::uint64_t kMaxAreas = 65535;

}  // namespace

void read_ball_finding_kind(MapReader& experiment, World& w) {
  read_ball_finding(experiment, w.sim, w.ball_finding);
}

TableShape ball_finding_table_shape(const World& w) {
  TableShape t;
  const std::uint64_t a = areas_of(w.ball_finding.grid);
  t.states = a * a;
  t.actions = agents::kNumGridActions;
  t.grid = grid_text(w.ball_finding.grid);
  return t;
}

/// What BallFindingEnv refuses at construction or at its first reset, refused here with marks.
void check_ball_finding_kind(const World& w, const Value& tree) {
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

std::string ball_finding_unused_key(const World& w, std::string_view path) {
  if (path == "robot.dribbler")
    return not_used_by_kind(
        w, "only kind 'confrontation' and keepaway's experiment.pass 'dribbler' spin a dribbler");
  if (path == "ball.position")
    return not_used_by_kind(
        w, "the ball starts at experiment.ball.position, and a goal does not reset it");
  if (path == "referee.reset_on_goal")
    return not_used_by_kind(w, "a goal never resets the field there");
  return "";
}

void describe_ball_finding(const World& w, std::ostream& o) {
  const auto& b = w.ball_finding;
  o << "areas      " << b.grid.cols << " x " << b.grid.rows
    << " cells + 2 goals = " << b.grid.cols * b.grid.rows + 2 << " areas, "
    << static_cast<long long>(b.grid.cols * b.grid.rows + 2) * (b.grid.cols * b.grid.rows + 2)
    << " states\n";
  o << "agent      start ";
  if (b.agent_random)
    o << "random";
  else
    o << "[" << fixed_digits(b.agent_start.x, 2) << ", " << fixed_digits(b.agent_start.y, 2) << "]";
  o << ", ball ";
  if (b.ball_random)
    o << "random";
  else
    o << "[" << fixed_digits(b.ball_position.x, 2) << ", " << fixed_digits(b.ball_position.y, 2)
      << "]";
  o << ", rewards step " << b.step_reward << " found " << b.found_reward << ", at most "
    << b.max_decisions << " decisions\n";
  o << "epoch      tolerance " << b.epoch.tolerance << " of a cell, timeout " << b.epoch.timeout
    << " s\n";
}

}  // namespace pitch::worlds
