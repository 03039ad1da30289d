// Ball rolling resistance and wall bounces, measured through the physics.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/match.h"
#include "sim_test_util.h"

namespace pitch::sim {
namespace {

// Rolls a ball from x = -1.5 along +x at v0 until it stops; returns the distance.
double stopping_distance(const WorldDef& def, double v0) {
  Match match(def);
  match.set_ball({-1.5, 0.0}, {v0, 0.0});
  for (int i = 0; i < 100000 && match.state().ball.velocity.norm() > 0.0; ++i) match.step({});
  EXPECT_EQ(match.state().fault, Fault::kNone);
  EXPECT_EQ(match.state().ball.velocity.norm(), 0.0) << "the ball never stopped";
  return match.state().ball.position.x + 1.5;
}

TEST(Ball, StoppingDistanceWithoutDampingIsV2Over2a) {
  WorldDef def = testing::make_world();
  def.ball.linear_damping = 0.0;
  def.ball.rolling_deceleration = 0.5;
  const double v0 = 1.2;
  EXPECT_NEAR(stopping_distance(def, v0), v0 * v0 / (2 * 0.5), 0.02 * v0 * v0 / (2 * 0.5));
}

// dv/dt = -a - c v stops after T = ln(1 + c v0 / a) / c, having rolled (v0 - a T) / c.
TEST(Ball, StoppingDistanceWithDamping) {
  WorldDef def = testing::make_world();
  const double a = def.ball.rolling_deceleration, c = 0.4, v0 = 1.2;
  def.ball.linear_damping = c;
  const double expected = (v0 - a * std::log(1 + c * v0 / a) / c) / c;
  const double measured = stopping_distance(def, v0);
  EXPECT_NEAR(measured, expected, 0.02 * expected);
  EXPECT_LT(measured, v0 * v0 / (2 * a) * 0.9) << "damping had no effect";
}

// Speed ratio of a head-on bounce off the top wall.
double bounce_ratio(double restitution, double speed) {
  WorldDef def = testing::make_world();
  def.field.wall_restitution = restitution;
  def.ball.rolling_deceleration = 0.0;
  def.ball.linear_damping = 0.0;
  Match match(def);
  match.set_ball({1.0, 1.2}, {0.0, speed});
  for (int i = 0; i < 10000 && match.state().ball.velocity.y > 0.0; ++i) match.step({});
  // A few more steps so that the contact is over.
  for (int i = 0; i < 3; ++i) match.step({});
  EXPECT_EQ(match.state().fault, Fault::kNone);
  return -match.state().ball.velocity.y / speed;
}

TEST(Ball, WallBounceFollowsConfiguredRestitution) {
  EXPECT_NEAR(bounce_ratio(0.5, 2.0), 0.5, 0.025);
  EXPECT_NEAR(bounce_ratio(0.8, 2.0), 0.8, 0.04);
  EXPECT_NEAR(bounce_ratio(0.3, 4.0), 0.3, 0.015);
}

TEST(Ball, SlowBouncesAreNotDead) {
  EXPECT_NEAR(bounce_ratio(0.5, 0.15), 0.5, 0.025);
}

}  // namespace
}  // namespace pitch::sim
