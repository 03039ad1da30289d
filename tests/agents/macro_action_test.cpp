// Grid macro-actions through the physics: reaching the neighbouring cell, walls, stay.
#include "agents/macro_action.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "learning/rng.h"
#include "sim/match.h"

namespace pitch::agents {
namespace {

sim::WorldDef one_robot_world() {
  sim::WorldDef def;
  def.teams[0].robots.emplace_back();
  def.ball.position = {1.95, 1.35};  // parked in a corner, out of the way
  return def;
}

struct Share {
  int moves = 0;
  int reached = 0;
  long steps = 0;
  /// Share of the moves that reached their target.
  double share() const { return static_cast<double>(reached) / moves; }
};

// Random moves (never stay) from random cell centres and headings, chained as in an episode.
Share random_moves(int cols, int rows, std::uint64_t seed, int episodes, int moves_each) {
  const sim::WorldDef def = one_robot_world();
  sim::Match match(def);
  const AreaGrid grid = make_area_grid(def.field, cols, rows);
  const EpochDef epoch;  // tolerance 0.3, timeout 1.5 s
  learning::Rng rng(seed);
  Share s;
  for (int e = 0; e < episodes; ++e) {
    match.reset();
    const sim::Vec2 c = area_centre(grid, static_cast<int>(rng.below(grid.num_cells())));
    match.set_robot_pose(0, {c.x, c.y, rng.uniform(-std::numbers::pi, std::numbers::pi)});
    for (int k = 0; k < moves_each; ++k) {
      const auto action = static_cast<GridAction>(1 + rng.below(4));
      const EpochOutcome out = run_macro_action(match, 0, grid, epoch, action);
      EXPECT_EQ(out.fault, sim::Fault::kNone);
      if (!out.moving) continue;
      ++s.moves;
      s.steps += out.physics_steps;
      if (out.reached) {
        ++s.reached;
        EXPECT_TRUE(within_tolerance(grid, epoch, match.state().robots[0].pose.position(),
                                     area_centre(grid, out.target_area)));
        EXPECT_EQ(area_of(grid, match.state().robots[0].pose.position()), out.target_area);
      }
    }
  }
  return s;
}

// Measured: 1.0000 of ~9,600 moves on 1602 and of ~9,500 on 402 (about 1 in 10,000 misses over
// longer runs); about 14.6 and 19.3 physics steps (0.24 s and 0.32 s) per move.
TEST(MacroAction, ReachesTheNeighbouringCellCentre1602) {
  const Share s = random_moves(40, 40, 11, 40, 60);
  std::printf("1602: %d moves, share reached %.4f, %.2f physics steps per move\n", s.moves,
              s.share(), static_cast<double>(s.steps) / s.moves);
  EXPECT_GT(s.moves, 2000);
  EXPECT_GE(s.share(), 0.99);
}

TEST(MacroAction, ReachesTheNeighbouringCellCentre402) {
  const Share s = random_moves(20, 20, 12, 40, 60);
  std::printf("402: %d moves, share reached %.4f, %.2f physics steps per move\n", s.moves,
              s.share(), static_cast<double>(s.steps) / s.moves);
  EXPECT_GT(s.moves, 2000);
  EXPECT_GE(s.share(), 0.99);
}

TEST(MacroAction, AMoveIntoAWallStaysInTheSameArea) {
  const sim::WorldDef def = one_robot_world();
  sim::Match match(def);
  const AreaGrid grid = make_area_grid(def.field, 40, 40);
  const EpochDef epoch;
  const int corner = cell_area(grid, 0, 0);
  const sim::Vec2 c = area_centre(grid, corner);
  match.set_robot_pose(0, {c.x, c.y, 0.3});
  for (GridAction a : {GridAction::kLeft, GridAction::kDown, GridAction::kStay}) {
    const EpochOutcome out = run_macro_action(match, 0, grid, epoch, a);
    EXPECT_FALSE(out.moving);
    EXPECT_FALSE(out.reached);
    EXPECT_EQ(out.start_area, corner);
    EXPECT_EQ(out.target_area, corner);
    EXPECT_EQ(out.physics_steps, stay_steps(epoch, def.physics.dt));
    EXPECT_EQ(area_of(grid, match.state().robots[0].pose.position()), corner);
  }
  // Top wall: up stays; the next move down leaves.
  const int top = cell_area(grid, 7, 39);
  const sim::Vec2 t = area_centre(grid, top);
  match.set_robot_pose(0, {t.x, t.y, 1.0});
  EXPECT_FALSE(run_macro_action(match, 0, grid, epoch, GridAction::kUp).moving);
  EXPECT_EQ(area_of(grid, match.state().robots[0].pose.position()), top);
  const EpochOutcome down = run_macro_action(match, 0, grid, epoch, GridAction::kDown);
  EXPECT_TRUE(down.reached);
  EXPECT_EQ(area_of(grid, match.state().robots[0].pose.position()), cell_area(grid, 7, 38));
}

TEST(MacroAction, EntersAndLeavesAGoalThroughItsMouth) {
  const sim::WorldDef def = one_robot_world();
  sim::Match match(def);
  for (int cols : {20, 40}) {
    match.reset();
    const AreaGrid grid = make_area_grid(def.field, cols, cols);
    const EpochDef epoch;
    const int mouth = cell_area(grid, 0, grid.rows / 2);
    const sim::Vec2 c = area_centre(grid, mouth);
    match.set_robot_pose(0, {c.x, c.y, 0.0});
    const EpochOutcome in = run_macro_action(match, 0, grid, epoch, GridAction::kLeft);
    EXPECT_EQ(in.target_area, grid.home_goal());
    EXPECT_TRUE(in.reached) << cols;
    EXPECT_EQ(area_of(grid, match.state().robots[0].pose.position()), grid.home_goal());
    const EpochOutcome out = run_macro_action(match, 0, grid, epoch, GridAction::kRight);
    EXPECT_TRUE(out.reached) << cols;
    EXPECT_EQ(area_of(grid, match.state().robots[0].pose.position()), mouth);
  }
}

TEST(MacroAction, TheHookEndsTheEpoch) {
  const sim::WorldDef def = one_robot_world();
  sim::Match match(def);
  const AreaGrid grid = make_area_grid(def.field, 20, 20);
  const sim::Vec2 c = area_centre(grid, 125);
  match.set_robot_pose(0, {c.x, c.y, 0.0});
  int calls = 0;
  const EpochOutcome out =
      run_macro_action(match, 0, grid, EpochDef{}, GridAction::kRight, grid_drive_params(),
                       [&](const sim::MatchState&) { return ++calls == 3; });
  EXPECT_TRUE(out.stopped);
  EXPECT_FALSE(out.reached);
  EXPECT_EQ(out.physics_steps, 3);
  EXPECT_EQ(match.state().tick, 3);
}

TEST(MacroAction, TimeoutAndStayLengths) {
  EpochDef e;
  EXPECT_EQ(timeout_steps(e, 1.0 / 60.0), 90);
  EXPECT_EQ(stay_steps(e, 1.0 / 60.0), 6);
  e.timeout = 0.001;
  e.stay = 0.001;
  EXPECT_EQ(timeout_steps(e, 1.0 / 60.0), 1);
  EXPECT_EQ(stay_steps(e, 1.0 / 60.0), 1);
}

}  // namespace
}  // namespace pitch::agents
