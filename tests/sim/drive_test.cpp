// The differential-drive model, measured through the physics.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/match.h"
#include "sim_test_util.h"

namespace pitch::sim {
namespace {

using testing::make_world;
using testing::run;
using testing::steps;

// Distance travelled per second over a window after the robot has reached steady speed.
TEST(Drive, TopSpeedMatchesConfig) {
  const WorldDef def = make_world({{-1.5, 0.0, 0.0}});
  const double vmax = def.teams[0].robots[0].max_wheel_speed;
  Match match(def);
  run(match, steps(def, 0.5), {{vmax, vmax}});  // 0.25 s of slew, then cruising
  const Vec2 p0 = match.state().robots[0].pose.position();
  const MatchState& s = run(match, steps(def, 0.5), {{vmax, vmax}});
  const double measured = (s.robots[0].pose.position() - p0).norm() / 0.5;
  EXPECT_NEAR(measured, vmax, 0.05 * vmax);
  EXPECT_NEAR(s.robots[0].velocity.norm(), vmax, 0.05 * vmax);
}

TEST(Drive, CommandsAreClampedToMaxWheelSpeed) {
  const WorldDef def = make_world({{-1.5, 0.0, 0.0}});
  Match match(def);
  const MatchState& s = run(match, steps(def, 0.6), {{10.0, 10.0}});
  EXPECT_NEAR(s.robots[0].velocity.x, def.teams[0].robots[0].max_wheel_speed, 0.02);
}

TEST(Drive, EqualWheelsDriveStraight) {
  const double heading = 0.6;
  const WorldDef def = make_world({{-1.0, -0.5, heading}});
  Match match(def);
  const MatchState& s = run(match, steps(def, 0.8), {{0.8, 0.8}});
  const Pose p = s.robots[0].pose;
  const Vec2 d = p.position() - Vec2{-1.0, -0.5};
  const double sideways = -std::sin(heading) * d.x + std::cos(heading) * d.y;
  EXPECT_GT(d.norm(), 0.4);
  EXPECT_NEAR(sideways, 0.0, 1e-3);
  EXPECT_NEAR(p.heading, heading, 1e-3);
}

TEST(Drive, AccelerationIsSlewLimited) {
  const WorldDef def = make_world({{-1.5, 0.0, 0.0}});
  Match match(def);
  const MatchState& s = run(match, steps(def, 0.1), {{1.5, 1.5}});
  const double accel = def.teams[0].robots[0].max_wheel_accel;
  EXPECT_NEAR(s.robots[0].velocity.x, accel * 0.1, 0.05 * accel * 0.1);
}

TEST(Drive, TractionLimitsAcceleration) {
  WorldDef def = make_world({{-1.5, 0.0, 0.0}});
  def.teams[0].robots[0].traction = 0.2;  // mu * g = 1.96 m/s^2, below the 6 m/s^2 slew
  Match match(def);
  const MatchState& s = run(match, steps(def, 0.2), {{1.5, 1.5}});
  EXPECT_NEAR(s.robots[0].velocity.x / 0.2, 0.2 * 9.81, 0.05 * 0.2 * 9.81);
}

// (v, -v) turns in place at 2 v / wheel_base.
void expect_turn_rate(double v) {
  const WorldDef def = make_world({{0.5, 0.3, 0.0}});
  const double expected = 2 * v / def.teams[0].robots[0].wheel_base;
  Match match(def);
  run(match, steps(def, 0.5), {{-v, v}});
  double turned = 0.0, previous = match.state().robots[0].pose.heading;
  const int n = steps(def, 0.5);
  for (int i = 0; i < n; ++i) {
    const double h = match.step(std::vector<WheelCommand>{{-v, v}}).robots[0].pose.heading;
    turned += std::remainder(h - previous, 2 * std::numbers::pi);
    previous = h;
  }
  EXPECT_NEAR(turned / (n * def.physics.dt), expected, 0.05 * expected) << "v " << v;
  EXPECT_NEAR(match.state().robots[0].angular_velocity, expected, 0.05 * expected);
  const Vec2 drift = match.state().robots[0].pose.position() - Vec2{0.5, 0.3};
  EXPECT_LT(drift.norm(), 2e-3) << "turning in place moved the robot";
}

TEST(Drive, OppositeWheelsTurnInPlace) {
  expect_turn_rate(0.2);
  expect_turn_rate(0.5);
  expect_turn_rate(1.5);
}

// Unequal wheels drive a circle of radius (b/2)(r+l)/(r-l); a robot sliding sideways would not.
TEST(Drive, ArcRadiusMatchesKinematics) {
  const WorldDef def = make_world({{0.0, 0.0, 0.0}});
  const double l = 0.5, r = 1.0, b = def.teams[0].robots[0].wheel_base;
  const double radius = b / 2 * (r + l) / (r - l);
  Match match(def);
  run(match, steps(def, 1.0), {{l, r}});
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (int i = 0; i < steps(def, 1.0); ++i) {
    const Vec2 p = match.step(std::vector<WheelCommand>{{l, r}}).robots[0].pose.position();
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  EXPECT_NEAR((max_x - min_x) / 2, radius, 0.05 * radius);
  EXPECT_NEAR((max_y - min_y) / 2, radius, 0.05 * radius);
}

TEST(Drive, RobotStopsWhenCommandedZero) {
  const WorldDef def = make_world({{-1.0, 0.0, 0.0}});
  Match match(def);
  run(match, steps(def, 0.5), {{1.0, 1.0}});
  const MatchState& s = run(match, steps(def, 0.5), {{0.0, 0.0}});
  EXPECT_EQ(s.robots[0].velocity.norm(), 0.0);
}

TEST(Drive, RobotPushesTheBall) {
  WorldDef def = make_world({{-0.5, 0.0, 0.0}});
  Match match(def);
  const MatchState& s = run(match, steps(def, 1.0), {{0.5, 0.5}});
  EXPECT_GT(s.ball.position.x, 0.05);
  EXPECT_NEAR(s.ball.position.y, 0.0, 0.05);
}

TEST(Drive, KickerGivesItsImpulseToATouchingBall) {
  WorldDef def = make_world({{-0.5, 0.0, 0.0}});
  def.teams[0].robots[0].kicker = {.enabled = true, .impulse = 0.03};
  def.ball.rolling_deceleration = 0.0;
  def.ball.linear_damping = 0.0;
  def.ball.position = {-0.5 + 0.0375 + 0.0213 + 0.002, 0.0};
  Match match(def);
  const MatchState& s = match.step(std::vector<WheelCommand>{{0.0, 0.0, true}});
  EXPECT_NEAR(s.ball.velocity.x, 0.03 / def.ball.mass, 0.02 * 0.03 / def.ball.mass);
  EXPECT_NEAR(s.ball.velocity.y, 0.0, 1e-6);
}

TEST(Drive, KickerDoesNothingWhenDisabledOrOutOfReach) {
  WorldDef def = make_world({{-0.5, 0.0, 0.0}});
  def.ball.position = {-0.5 + 0.0375 + 0.0213 + 0.002, 0.0};
  Match disabled(def);
  EXPECT_EQ(disabled.step(std::vector<WheelCommand>{{0.0, 0.0, true}}).ball.velocity.norm(), 0.0);
  def.teams[0].robots[0].kicker.enabled = true;
  def.ball.position.x += 0.02;
  Match far(def);
  EXPECT_EQ(far.step(std::vector<WheelCommand>{{0.0, 0.0, true}}).ball.velocity.norm(), 0.0);
}

}  // namespace
}  // namespace pitch::sim
