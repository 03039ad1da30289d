// The referee: table-driven on synthetic snapshots, and through the physics with scripted drives.
#include "sim/referee.h"

#include <gtest/gtest.h>

#include <numbers>

#include "sim/match.h"
#include "sim_test_util.h"

namespace pitch::sim {
namespace {

using testing::make_world;
using testing::run;
using testing::steps;

constexpr double kPi = std::numbers::pi;
constexpr double kHalf = 0.0375;    // half a robot
constexpr double kRadius = 0.0213;  // ball

TEST(BallGap, OfASquareBody) {
  EXPECT_NEAR(ball_gap({0, 0, 0}, 0.075, {0.1, 0.0}, kRadius), 0.1 - kHalf - kRadius, 1e-12);
  EXPECT_NEAR(ball_gap({0, 0, kPi / 2}, 0.075, {0.0, -0.1}, kRadius), 0.1 - kHalf - kRadius, 1e-12);
  // Off the corner of a robot turned by 45 degrees the corner is sqrt(2) * half away.
  EXPECT_NEAR(ball_gap({0, 0, kPi / 4}, 0.075, {0.1, 0.0}, kRadius),
              0.1 - std::sqrt(2.0) * kHalf - kRadius, 1e-12);
  EXPECT_NEAR(ball_gap({1, 1, 0}, 0.075, {1.1, 1.1}, 0.0), std::hypot(0.1 - kHalf, 0.1 - kHalf),
              1e-12);
}

// A synthetic match: robots placed by hand, the referee fed snapshots directly.
class RefereeTable : public ::testing::Test {
 protected:
  RefereeTable() : def_(make_world({{-1, 0, 0}, {-1, 0.5, 0}}, {{1, 0, kPi}})), ref_(def_) {
    state_.robot_count = 3;
    for (int i = 0; i < 3; ++i) {
      state_.robots[i].team = i < 2 ? 0 : 1;
      state_.robots[i].pose = {5.0 * i - 5.0, -1.0, 0.0};  // far from the ball
    }
  }
  // Puts the ball just in front of robot i, within the possession gap.
  void ball_at(int i) {
    const Pose p = state_.robots[i].pose;
    const double d = kHalf + kRadius + 0.01;
    state_.ball.position = {p.x + d * std::cos(p.heading), p.y + d * std::sin(p.heading)};
  }
  void ball_free() { state_.ball.position = {0.0, 1.0}; }
  void near(int i, Pose p) { state_.robots[i].pose = p; }
  void away(int i) { state_.robots[i].pose = {-1.5 + i, -1.2, 0.0}; }
  // Runs n steps; returns the number of steal events seen.
  int steps_n(int n) {
    int steals = 0;
    for (int k = 0; k < n; ++k) {
      state_.events = {};
      ref_.update(state_, def_.physics.dt);
      steals += state_.events.steal_team >= 0;
    }
    return steals;
  }
  int min_ticks() const { return 6; }  // 0.1 s at 60 Hz

  WorldDef def_;
  Referee ref_;
  MatchState state_;
};

TEST_F(RefereeTable, PossessionNeedsTheMinimumTime) {
  near(0, {0, 0, 0});
  ball_at(0);
  steps_n(min_ticks() - 1);
  EXPECT_EQ(state_.possession.robot, -1);
  steps_n(1);
  EXPECT_EQ(state_.possession.robot, 0);
  EXPECT_EQ(state_.possession.team, 0);
  EXPECT_TRUE(state_.events.possession_changed);
  steps_n(60);
  EXPECT_EQ(ref_.record().possessions[0], 1);
  EXPECT_NEAR(ref_.record().possession_time[0], 61 * def_.physics.dt, 1e-9);
  EXPECT_EQ(ref_.record().possession_time[1], 0.0);
}

TEST_F(RefereeTable, DirectTakeoverIsOneSteal) {
  near(0, {0, 0, 0});
  ball_at(0);
  steps_n(10);
  // The away robot sits on the other side of the ball: contested, team 0 keeps it.
  near(2, {state_.ball.position.x + kRadius + kHalf + 0.01, 0, kPi});
  EXPECT_EQ(steps_n(30), 0);
  EXPECT_EQ(state_.possession.team, 0);
  // The home robot leaves: the away robot takes over at once, a steal, counted once.
  away(0);
  EXPECT_EQ(steps_n(60), 1);
  EXPECT_EQ(state_.possession.robot, 2);
  EXPECT_EQ(ref_.record().steals[1], 1);
  EXPECT_EQ(ref_.record().steals[0], 0);
  EXPECT_EQ(ref_.record().possessions[0], 1);
  EXPECT_EQ(ref_.record().possessions[1], 1);
}

TEST_F(RefereeTable, ContestedFreeBallStaysFree) {
  near(0, {0, 0, 0});
  ball_at(0);
  near(2, {state_.ball.position.x + kRadius + kHalf + 0.01, 0, kPi});
  EXPECT_EQ(steps_n(30), 0);
  EXPECT_EQ(state_.possession.robot, -1);
  EXPECT_EQ(ref_.record().possessions[0] + ref_.record().possessions[1], 0);
}

TEST_F(RefereeTable, StealNeedsAShortFreeGap) {
  near(0, {0, 0, 0});
  ball_at(0);
  steps_n(10);
  away(0);
  ball_free();
  steps_n(30);  // 0.5 s free
  near(2, {0.5, 1.0, kPi});
  ball_at(2);
  EXPECT_EQ(steps_n(20), 1);
  EXPECT_EQ(ref_.record().steals[1], 1);

  // Free for 1.5 s: the home robot regaining it is a new possession but no steal.
  away(2);
  ball_free();
  steps_n(90);
  near(0, {0, 0, 0});
  ball_at(0);
  EXPECT_EQ(steps_n(20), 0);
  EXPECT_EQ(ref_.record().possessions[0], 2);
  EXPECT_EQ(ref_.record().steals[0], 0);
}

TEST_F(RefereeTable, SameTeamRegainingSoonIsOnePossession) {
  near(0, {0, 0, 0});
  ball_at(0);
  steps_n(10);
  away(0);
  ball_free();
  steps_n(20);
  near(1, {0.3, 0.3, 0});  // the teammate picks it up
  ball_at(1);
  steps_n(20);
  EXPECT_EQ(state_.possession.robot, 1);
  EXPECT_EQ(ref_.record().possessions[0], 1);
  EXPECT_EQ(ref_.record().steals[0] + ref_.record().steals[1], 0);
}

TEST_F(RefereeTable, GoalIsCountedOncePerEntry) {
  state_.ball.position = {2.1, 0.0};
  int goals = 0;
  for (int k = 0; k < 10; ++k) {
    state_.events = {};
    ref_.update(state_, def_.physics.dt);
    goals += state_.events.goal_team == 0;
  }
  EXPECT_EQ(goals, 1);
  EXPECT_EQ(state_.score[0], 1);
  EXPECT_EQ(state_.score[1], 0);
  ref_.reset();
  EXPECT_EQ(ref_.record().goals[0], 0);
}

// ---- Through the physics ----

TEST(RefereeMatch, BallRolledIntoThePlusXPocketIsAHomeGoalAndKicksOff) {
  WorldDef def = make_world({{-1.0, 0.3, 0.0}}, {{1.0, -0.3, kPi}});
  def.ball.position = {0.1, -0.2};
  Match match(def);
  match.set_robot_pose(0, {0.5, 0.8, 1.0});
  match.set_ball({1.5, 0.05}, {2.0, 0.0});
  int goal_steps = 0;
  for (int i = 0; i < steps(def, 2.0); ++i) {
    const MatchState& s = match.step(std::vector<WheelCommand>(2));
    if (s.events.goal_team >= 0) {
      ++goal_steps;
      EXPECT_EQ(s.events.goal_team, 0);
      // Kick-off: ball and robots back at their start poses, at rest.
      EXPECT_NEAR(s.ball.position.x, 0.1, 1e-6);
      EXPECT_NEAR(s.ball.position.y, -0.2, 1e-6);
      EXPECT_EQ(s.ball.velocity.norm(), 0.0);
      EXPECT_NEAR(s.robots[0].pose.x, -1.0, 1e-6);
      EXPECT_NEAR(s.robots[0].pose.heading, 0.0, 1e-6);
    }
  }
  EXPECT_EQ(goal_steps, 1);
  EXPECT_EQ(match.record().goals[0], 1);
  EXPECT_EQ(match.record().goals[1], 0);
  EXPECT_EQ(match.state().score[0], 1);
}

TEST(RefereeMatch, BallIntoTheMinusXPocketIsAnAwayGoal) {
  Match match(make_world());
  match.set_ball({-1.5, 0.0}, {-2.0, 0.1});
  run(match, 120, {});
  EXPECT_EQ(match.record().goals[1], 1);
  EXPECT_EQ(match.record().goals[0], 0);
}

TEST(RefereeMatch, NoResetOnGoalLeavesTheBallInThePocket) {
  WorldDef def = make_world();
  def.referee.reset_on_goal = false;
  Match match(def);
  match.set_ball({1.95, 0.0}, {0.5, 0.0});  // stops inside after bouncing off the back
  run(match, 240, {});
  EXPECT_EQ(match.record().goals[0], 1);
  EXPECT_GT(match.state().ball.position.x, 2.0);
}

// Slow enough that the ball (restitution 0.5 against robots) does not bounce out of the gap.
TEST(RefereeMatch, ARobotPushingTheBallHasPossession) {
  const WorldDef def = make_world({{-0.1, 0.0, 0.0}});
  Match match(def);
  const MatchState& s = run(match, steps(def, 1.5), {{0.15, 0.15}});
  EXPECT_EQ(s.possession.robot, 0);
  EXPECT_EQ(s.possession.team, 0);
  EXPECT_EQ(match.record().possessions[0], 1);
  EXPECT_GT(match.record().possession_time[0], 0.5);
}

// Home robot 0 holds the ball at its front; the away robot approaches from the other side.
class RefereeDuel : public ::testing::Test {
 protected:
  // The away robot's front face starts `gap` from the ball.
  static WorldDef world(double gap) {
    const double ball_x = -0.2 + kHalf + kRadius + 0.005;
    const double away_x = ball_x + kRadius + gap + kHalf;
    WorldDef def = make_world({{-0.2, 0.0, 0.0}}, {{away_x, 0.0, kPi}});
    def.ball.position = {ball_x, 0.0};
    return def;
  }
  // Steps n times with the given commands; counts steal events of each team.
  void drive(Match& match, int n, WheelCommand home, WheelCommand away,
             double away_stop_gap = -1.0) {
    for (int i = 0; i < n; ++i) {
      const MatchState& now = match.state();
      const double gap = ball_gap(now.robots[1].pose, 0.075, now.ball.position, kRadius);
      const std::vector<WheelCommand> c = {home, gap < away_stop_gap ? WheelCommand{} : away};
      const MatchState& s = match.step(c);
      if (s.events.steal_team >= 0) ++steal_events_[s.events.steal_team];
      if (s.possession.team == 1) ++away_ticks_;
    }
  }
  std::array<int, 2> steal_events_{};
  int away_ticks_ = 0;
};

TEST_F(RefereeDuel, BackingOffAndLosingTheBallIsOneSteal) {
  const WorldDef def = world(0.03);
  Match match(def);
  drive(match, 12, {}, {});
  ASSERT_EQ(match.state().possession.team, 0);
  // Home backs away, away drives onto the ball and keeps pushing it (slowly: see above).
  drive(match, steps(def, 2.0), {-0.6, -0.6}, {0.15, 0.15});
  EXPECT_EQ(match.state().possession.team, 1);
  EXPECT_EQ(match.record().steals[1], 1);
  EXPECT_EQ(match.record().steals[0], 0);
  EXPECT_EQ(steal_events_[1], 1);
  EXPECT_EQ(match.record().possessions[0], 1);
  EXPECT_EQ(match.record().possessions[1], 1);
}

TEST_F(RefereeDuel, ALongFreeBallIsNoSteal) {
  const WorldDef def = world(1.1);
  Match match(def);
  drive(match, 12, {}, {});
  ASSERT_EQ(match.state().possession.team, 0);
  drive(match, steps(def, 0.3), {-0.6, -0.6}, {0.0, 0.0});
  // About 4 s to cover 1.1 m: far over a second of free ball.
  drive(match, steps(def, 2.0), {}, {0.4, 0.4});
  drive(match, steps(def, 3.0), {}, {0.15, 0.15});
  EXPECT_EQ(match.state().possession.team, 1);
  EXPECT_EQ(match.record().possessions[1], 1);
  EXPECT_EQ(match.record().steals[1], 0);
  EXPECT_EQ(steal_events_[1], 0);
}

TEST_F(RefereeDuel, AContestedBallIsNotASteal) {
  const WorldDef def = world(0.1);
  Match match(def);
  drive(match, 12, {}, {});
  ASSERT_EQ(match.state().possession.team, 0);
  // The away robot closes in on the ball and stays within the gap: both teams in range.
  drive(match, steps(def, 3.0), {}, {0.1, 0.1}, 0.012);
  const RobotState& home = match.state().robots[0];
  const RobotState& away = match.state().robots[1];
  const double ball = match.state().ball.position.x;
  EXPECT_LT(away.pose.x - ball, kHalf + kRadius + 0.02) << "the away robot never arrived";
  EXPECT_LT(ball - home.pose.x, kHalf + kRadius + 0.02) << "the home robot lost contact";
  EXPECT_EQ(match.state().possession.team, 0);
  EXPECT_EQ(match.record().steals[0] + match.record().steals[1], 0);
  EXPECT_EQ(away_ticks_, 0);
}

}  // namespace
}  // namespace pitch::sim
