// The dribbler on the physics: it holds the ball through turns and drives within its limit,
// loses it past the limit or to a push, lets the kicker release it, and is deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/match.h"
#include "sim/referee.h"
#include "sim_test_util.h"

namespace pitch::sim {
namespace {

using testing::make_world;
using testing::run;
using testing::steps;

constexpr double kPi = std::numbers::pi;
constexpr double kHalf = 0.0375;    // half a robot
constexpr double kRadius = 0.0213;  // ball
constexpr double kWheelBase = 0.065;

// One home robot at the origin facing +x with the ball touching its front face (1 mm gap),
// its dribbler on; optionally an away robot.
WorldDef dribbler_world(std::vector<Pose> away = {}) {
  WorldDef def = make_world({{0.0, 0.0, 0.0}}, away);
  def.teams[0].robots[0].dribbler.enabled = true;
  def.teams[0].robots[0].kicker.enabled = true;
  def.ball.position = {kHalf + kRadius + 0.001, 0.0};
  return def;
}

// Wheel speeds that turn in place at w rad/s (counter-clockwise), dribbler spinning.
WheelCommand turn(double w) {
  const double v = w * kWheelBase / 2;
  return {-v, v, false, true};
}

// The ball's gap to the front face of robot 0 (negative y offsets count as well).
double front_gap(const MatchState& s) {
  return ball_gap(s.robots[0].pose, 2 * kHalf, s.ball.position, kRadius);
}

// The ball's position in robot 0's frame.
Vec2 in_robot_frame(const MatchState& s) {
  const Pose p = s.robots[0].pose;
  const Vec2 d = s.ball.position - p.position();
  return {std::cos(p.heading) * d.x + std::sin(p.heading) * d.y,
          -std::sin(p.heading) * d.x + std::cos(p.heading) * d.y};
}

// Turns robot 0 in place at w rad/s until it has turned `angle` radians (or `seconds` passed);
// returns the angle turned.
double turn_by(Match& match, double w, double angle, double seconds) {
  double turned = 0.0;
  double last = match.state().robots[0].pose.heading;
  const int n = steps(match.def(), seconds);
  for (int i = 0; i < n && turned < angle; ++i) {
    const MatchState& s = match.step(std::vector<WheelCommand>{turn(w)});
    turned += std::remainder(s.robots[0].pose.heading - last, 2 * kPi);
    last = s.robots[0].pose.heading;
  }
  return turned;
}

TEST(Dribbler, HoldsTheBallThroughAHalfTurn) {
  Match match(dribbler_world());
  run(match, 6, {{0.0, 0.0, false, true}});
  ASSERT_TRUE(match.state().robots[0].holding);
  const double turned = turn_by(match, 4.0, kPi, 3.0);
  const MatchState& s = run(match, 20, {{0.0, 0.0, false, true}});
  EXPECT_GE(turned, kPi);
  EXPECT_TRUE(s.robots[0].holding);
  const Vec2 local = in_robot_frame(s);
  EXPECT_LT(front_gap(s), 0.005);
  EXPECT_NEAR(local.y, 0.0, 0.005);     // pulled back to the middle of the face
  EXPECT_LT(s.ball.position.x, -0.04);  // now behind where the robot started facing
}

TEST(Dribbler, HoldsTheBallWhileDrivingForwardAndBraking) {
  // Braking within the limit (hold_force / m = 3.3 m/s^2): 0.6 m/s to rest in 0.4 s.
  Match match(dribbler_world());
  run(match, steps(match.def(), 1.0), {{0.6, 0.6, false, true}});
  const int n = steps(match.def(), 0.4);
  for (int i = 1; i <= n; ++i) {
    const double v = 0.6 * (n - i) / n;
    match.step(std::vector<WheelCommand>{{v, v, false, true}});
  }
  const MatchState& s = run(match, 10, {{0.0, 0.0, false, true}});
  EXPECT_GT(s.robots[0].pose.x, 0.3);
  EXPECT_TRUE(s.robots[0].holding);
  EXPECT_LT(front_gap(s), 0.005);
}

TEST(Dribbler, LosesTheBallTurningPastItsLimit) {
  // sqrt(hold_force / (m d)) = sqrt(0.15 / (0.046 * 0.0598)) = 7.4 rad/s: at 14 rad/s the
  // ball is flung off.
  Match match(dribbler_world());
  run(match, 6, {{0.0, 0.0, false, true}});
  turn_by(match, 14.0, 2 * kPi, 2.0);
  const MatchState& s = run(match, 20, {{0.0, 0.0, false, true}});
  EXPECT_FALSE(s.robots[0].holding);
  EXPECT_GT(front_gap(s), 0.02);
}

TEST(Dribbler, LosesTheBallReversingPastItsLimit) {
  // Reversing at the wheels' full 6 m/s^2 would need 0.28 N on the ball, more than 0.15 N.
  Match match(dribbler_world());
  run(match, 6, {{0.0, 0.0, false, true}});
  run(match, steps(match.def(), 0.5), {{-1.0, -1.0, false, true}});
  const MatchState& s = run(match, 10, {{0.0, 0.0, false, true}});
  EXPECT_FALSE(s.robots[0].holding);
  EXPECT_GT(front_gap(s), 0.05);
}

TEST(Dribbler, AStrongerDribblerHoldsAFasterTurn) {
  WorldDef def = dribbler_world();
  def.teams[0].robots[0].dribbler.hold_force = 1.0;
  Match match(def);
  run(match, 6, {{0.0, 0.0, false, true}});
  turn_by(match, 14.0, 2 * kPi, 2.0);
  const MatchState& s = run(match, 20, {{0.0, 0.0, false, true}});
  EXPECT_TRUE(s.robots[0].holding);
  EXPECT_LT(front_gap(s), 0.005);
}

TEST(Dribbler, LosesTheBallToAnOpponentsPush) {
  // The away robot drives across the front of the holder, into the ball's side.
  Match match(dribbler_world({{kHalf + kRadius + 0.02, 0.12, -kPi / 2}}));
  run(match, 6, {{0.0, 0.0, false, true}, {0.0, 0.0}});
  ASSERT_TRUE(match.state().robots[0].holding);
  const MatchState& s = run(match, steps(match.def(), 1.0), {{0.0, 0.0, false, true}, {0.5, 0.5}});
  EXPECT_FALSE(s.robots[0].holding);
  EXPECT_GT(front_gap(s), 0.02);
  EXPECT_LT(s.ball.position.y, -0.05);
}

TEST(Dribbler, TheKickerReleasesTheBall) {
  WorldDef def = dribbler_world();
  def.teams[0].robots[0].kicker.impulse = 0.03;
  Match match(def);
  run(match, 6, {{0.0, 0.0, false, true}});
  const MatchState& kicked = match.step(std::vector<WheelCommand>{{0.0, 0.0, true, true}});
  EXPECT_FALSE(kicked.robots[0].holding);
  EXPECT_NEAR(kicked.ball.velocity.x, 0.03 / def.ball.mass, 0.05 * 0.03 / def.ball.mass);
  // The dribbler keeps spinning; the ball is gone all the same.
  const MatchState& s = run(match, steps(def, 0.5), {{0.0, 0.0, false, true}});
  EXPECT_FALSE(s.robots[0].holding);
  EXPECT_GT(s.ball.position.x, 0.2);
}

TEST(Dribbler, APassGoesAlongTheHeading) {
  Match match(dribbler_world());
  run(match, 6, {{0.0, 0.0, false, true}});
  turn_by(match, 3.0, kPi / 3, 2.0);
  run(match, 30, {{0.0, 0.0, false, true}});  // settle
  ASSERT_TRUE(match.state().robots[0].holding);
  const double heading = match.state().robots[0].pose.heading;
  match.step(std::vector<WheelCommand>{{0.0, 0.0, true, true}});
  const MatchState& s = run(match, steps(match.def(), 0.3), {{0.0, 0.0}});
  const Vec2 v = s.ball.velocity;
  ASSERT_GT(v.norm(), 0.3);
  EXPECT_NEAR(std::atan2(v.y, v.x), heading, 2.0 * kPi / 180);
}

TEST(Dribbler, GripsOnlyWhenOnAndSpinning) {
  WorldDef def = dribbler_world();
  Match idle(def);
  EXPECT_FALSE(run(idle, 6, {{0.0, 0.0}}).robots[0].holding);
  def.teams[0].robots[0].dribbler.enabled = false;
  Match off(def);
  EXPECT_FALSE(run(off, 6, {{0.0, 0.0, false, true}}).robots[0].holding);
  // Without a dribbler a reversing robot leaves the ball where it was.
  const MatchState& s = run(off, steps(def, 0.5), {{-0.3, -0.3, false, true}});
  EXPECT_NEAR(s.ball.position.x, kHalf + kRadius + 0.001, 1e-6);
}

TEST(Dribbler, IsDeterministic) {
  const auto play = [](const WorldDef& def) {
    Match match(def);
    for (int i = 0; i < 300; ++i) {
      const double w = 6.0 * std::sin(i * 0.05);
      const double v = 0.3 * std::cos(i * 0.03);
      WheelCommand c{v - w * kWheelBase / 2, v + w * kWheelBase / 2, i % 97 == 96, true};
      match.step(std::vector<WheelCommand>{c, {0.4, 0.5}});
    }
    return hash_state(match.state());
  };
  WorldDef def = dribbler_world({{0.5, 0.2, kPi}});
  def.noise.wheel_jitter = 0.05;
  const std::uint64_t a = play(def);
  EXPECT_EQ(a, play(def));
  def.seed = 2;
  EXPECT_NE(a, play(def));
}

TEST(Dribbler, RejectsNegativeLimits) {
  WorldDef def = dribbler_world();
  def.teams[0].robots[0].dribbler.hold_force = -1.0;
  EXPECT_THROW(Match{def}, std::invalid_argument);
  def.teams[0].robots[0].dribbler.hold_force = 0.1;
  def.teams[0].robots[0].dribbler.reach = std::nan("");
  EXPECT_THROW(Match{def}, std::invalid_argument);
}

// The contest rule: a ball both teams touch goes to the side whose dribbler grips it.
TEST(Dribbler, RefereeGivesAContestedBallToTheGrippingSide) {
  WorldDef def = dribbler_world({{2 * (kHalf + kRadius) + 0.002, 0.0, kPi}});
  def.referee.contest_by_dribbler = true;
  def.teams[1].robots[0].dribbler.enabled = true;
  {
    // Only home grips: home holds it although the away robot touches the ball too.
    Match match(def);
    const MatchState& s = run(match, 20, {{0.0, 0.0, false, true}, {0.0, 0.0}});
    EXPECT_EQ(s.possession.robot, 0);
  }
  {
    // Both grip: nobody holds it.
    Match match(def);
    const MatchState& s = run(match, 20, {{0.0, 0.0, false, true}, {0.0, 0.0, false, true}});
    EXPECT_EQ(s.possession.robot, -1);
  }
  {
    // The old rule: a free contested ball stays free, whoever grips.
    def.referee.contest_by_dribbler = false;
    Match match(def);
    const MatchState& s = run(match, 20, {{0.0, 0.0, false, true}, {0.0, 0.0}});
    EXPECT_EQ(s.possession.robot, -1);
  }
}

}  // namespace
}  // namespace pitch::sim
