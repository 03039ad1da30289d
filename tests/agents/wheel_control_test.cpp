// WheelControl (the continuous mode): the observation layout and bounds, and step_wheels on
// BallFindingEnv and ShootEnv: a constant wheel-speed decision moves the robot as the physics
// says, and rewards, ends and counters are those of step().
#include "agents/wheel_control.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "agents/ball_finding.h"
#include "agents/shoot.h"
#include "learning/rng.h"
#include "sim/field.h"

namespace pitch::agents {
namespace {

sim::WorldDef platform() {
  sim::WorldDef def;
  def.teams[0].robots.emplace_back();
  return def;
}

BallFindingDef fixed() {
  BallFindingDef def;
  def.grid = {20, 20};
  return def;  // start [-1.0, -0.5, 0], ball [1.0, 0.5]
}

TEST(WheelControl, ObservationLayoutAndBounds) {
  const sim::WorldDef w = platform();
  std::array<float, 16> low{}, high{};
  observation_bounds(w, 2, low.data(), high.data());
  const float x = static_cast<float>(w.field.length / 2 + w.field.goal.depth);
  EXPECT_EQ(high[0], x + static_cast<float>(sim::kRobotEscapeMargin));
  EXPECT_EQ(high[1], static_cast<float>(w.field.width / 2 + sim::kRobotEscapeMargin));
  EXPECT_EQ(high[2], static_cast<float>(std::numbers::pi));
  EXPECT_EQ(high[3], static_cast<float>(w.referee.max_speed));
  EXPECT_EQ(high[5], std::numeric_limits<float>::infinity());
  EXPECT_EQ(high[12], x);  // the ball: no wall margin
  for (std::size_t i = 0; i < low.size(); ++i) EXPECT_EQ(low[i], -high[i]);

  sim::MatchState s;
  s.robot_count = 2;
  s.robots[1].pose = {0.5, -0.25, 1.0};
  s.robots[1].velocity = {0.1, 0.2};
  s.robots[1].angular_velocity = -3.0;
  s.ball = {{9.0, 0.125}, {-0.5, 0.75}};  // x far outside: clamped
  std::array<float, 10> out{};
  const std::array<int, 1> robots{1};
  observe(w, s, robots, out.data());
  const std::array<float, 10> want{0.5f, -0.25f, 1.0f, 0.1f, 0.2f, -3.0f, x, 0.125f, -0.5f, 0.75f};
  EXPECT_EQ(out, want);
}

TEST(WheelControl, EqualWheelSpeedsDriveStraightAlongTheHeading) {
  BallFindingEnv env(platform(), fixed(), 0);
  learning::Rng rng(1);
  const std::uint32_t s0 = env.reset(rng);
  EXPECT_EQ(env.default_physics_steps(), 6);  // stay 0.1 s at 60 Hz
  learning::Step st;
  for (int i = 0; i < 10; ++i) st = env.step_wheels({1.0, 1.0}, 6);
  const sim::RobotState& r = env.match().state().robots[0];
  // The wheels slew 0.1 m/s per step to 1 m/s: 0.1 + ... + 1.0 over 10 steps, then 50 at 1 m/s.
  EXPECT_NEAR(r.pose.x, -1.0 + (5.5 + 50.0) / 60.0, 1e-3);
  EXPECT_NEAR(r.pose.y, -0.5, 1e-4);
  EXPECT_NEAR(r.pose.heading, 0.0, 1e-4);
  EXPECT_NEAR(r.velocity.x, 1.0, 1e-3);
  EXPECT_EQ(env.episode().decisions, 10u);
  EXPECT_EQ(env.episode().physics_steps, 60u);
  EXPECT_EQ(env.episode().moves, 0u);
  EXPECT_TRUE(env.action_path().empty());
  EXPECT_FALSE(st.terminal || st.truncated);
  EXPECT_NE(st.next_state, s0);  // a new area, the same state index scheme
  EXPECT_EQ(st.next_state, env.state());
  // The shaping term on the areas before and after, as step(): progress 0 here.
  EXPECT_EQ(st.reward, -1.0);
}

TEST(WheelControl, ReachingTheBallEndsTheDecisionEarlyWithTheFoundReward) {
  BallFindingDef def = fixed();
  def.agent_start = {0.6, 0.5, 0.0};  // two cells left of the ball, facing it
  BallFindingEnv env(platform(), def, 0);
  learning::Rng rng(1);
  env.reset(rng);
  learning::Step st;
  int decisions = 0;
  while (!st.terminal && !st.truncated && decisions < 20) {
    st = env.step_wheels({1.0, 1.0}, 30);
    ++decisions;
  }
  EXPECT_TRUE(st.terminal && st.success);
  EXPECT_EQ(st.reward, def.found_reward);
  EXPECT_NE(env.episode().physics_steps, static_cast<std::uint64_t>(30 * decisions));
  EXPECT_THROW(env.step_wheels({0.0, 0.0}, 1), std::logic_error);
}

TEST(WheelControl, RefusesNoPhysicsSteps) {
  BallFindingEnv env(platform(), fixed(), 0);
  learning::Rng rng(1);
  env.reset(rng);
  EXPECT_THROW(env.step_wheels({0.0, 0.0}, 0), std::invalid_argument);
}

sim::WorldDef shoot_world() {
  sim::WorldDef w;
  w.teams[0].robots.emplace_back();
  w.teams[0].robots[0].kicker.enabled = true;
  w.teams[1].robots.emplace_back();
  w.referee.possession_gap = 0.03;
  return w;
}

TEST(WheelControl, ShootStandingStillTimesOutWithTheBall) {
  ShootDef def;
  def.max_decisions = 4;
  ShootEnv env(shoot_world(), def, 0);
  learning::Rng rng(2);
  env.reset(rng);
  ASSERT_TRUE(env.has_ball());
  learning::Step st;
  for (int i = 0; i < 4; ++i) st = env.step_wheels({0.0, 0.0}, 6);
  EXPECT_TRUE(st.truncated && !st.terminal);
  EXPECT_EQ(env.episode().timeout, 1);
  EXPECT_EQ(env.episode().physics_steps, 24u);
  EXPECT_EQ(env.episode().shots + env.episode().dribbles + env.episode().moves, 0);
  EXPECT_DOUBLE_EQ(st.reward, def.rewards.step + def.rewards.timeout);
  EXPECT_EQ(env.observed_robots().size(), 2u);
  EXPECT_EQ(env.observation_size(), 16);
}

TEST(WheelControl, ShootPushingTheBallAtFullSpeedEndsInAnEvent) {
  ShootEnv env(shoot_world(), ShootDef{}, 0);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    learning::Rng rng(seed);
    env.reset(rng);
    learning::Step st;
    while (!st.terminal && !st.truncated) st = env.step_wheels({1.5, 1.5}, 6);
    const ShootEpisode& e = env.episode();
    EXPECT_EQ(e.goal + e.save + e.own_goal + e.timeout + e.fault, 1) << "seed " << seed;
    if (e.goal) {
      EXPECT_TRUE(st.terminal && st.success);
    }
  }
}

}  // namespace
}  // namespace pitch::agents
