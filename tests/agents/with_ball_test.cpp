// The with-ball actions on the dribbler: turning keeps the ball, a pass reaches a standing
// teammate who traps it, a receive-turn-pass cycle is fast, a dribble arrives with the ball, a
// shot at a post scores.
#include "agents/with_ball.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "sim/field.h"
#include "sim/match.h"
#include "sim/referee.h"

namespace pitch::agents {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHalf = 0.0375;
constexpr double kRadius = 0.0213;

// Home robots at `poses` with dribbler and kicker, the ball touching robot 0's front face.
sim::WorldDef world(std::vector<sim::Pose> poses) {
  sim::WorldDef def;
  def.ball.restitution = 0.1;
  for (const sim::Pose& p : poses) {
    sim::RobotDef r;
    r.start = p;
    r.kicker = {.enabled = true, .impulse = 0.05};
    r.dribbler.enabled = true;
    def.teams[0].robots.push_back(r);
  }
  const sim::Pose p = poses[0];
  const double d = kHalf + kRadius + 0.001;
  def.ball.position = {p.x + d * std::cos(p.heading), p.y + d * std::sin(p.heading)};
  return def;
}

// Steps the match with the given controllers (empty: dribbler on, wheels stopped) until `until`
// holds or `seconds` pass; returns the number of steps.
using Controllers = std::vector<std::optional<WithBallAction>>;
template <typename Until>
int play(sim::Match& match, Controllers& c, double seconds, Until until) {
  const int n = static_cast<int>(seconds / match.def().physics.dt);
  std::vector<sim::WheelCommand> cmd(static_cast<std::size_t>(match.robot_count()));
  for (int i = 0; i < n; ++i) {
    for (std::size_t r = 0; r < cmd.size(); ++r)
      cmd[r] = c[r] ? c[r]->command(match.state()) : sim::WheelCommand{0, 0, false, true};
    match.step(cmd);
    if (until(match.state())) return i + 1;
  }
  return n;
}

double gap(const sim::MatchState& s, int robot) {
  return sim::ball_gap(s.robots[static_cast<std::size_t>(robot)].pose, 2 * kHalf, s.ball.position,
                       kRadius);
}

TEST(WithBall, HoldLimitsFollowTheDribbler) {
  sim::RobotDef r;
  r.dribbler.hold_force = 0.15;
  const sim::BallDef b;
  const HoldLimits l = hold_limits(r, b, 1.0);
  EXPECT_NEAR(l.turn_rate, std::sqrt(0.15 / (0.046 * 0.0588)), 1e-9);
  EXPECT_NEAR(l.accel, 0.15 / 0.046, 1e-9);
  EXPECT_NEAR(hold_limits(r, b, 0.5).turn_accel, 0.5 * l.turn_accel, 1e-9);
}

TEST(WithBall, PassPowerGrowsWithDistanceUpToFull) {
  sim::RobotDef r;
  r.kicker.impulse = 0.05;
  const sim::BallDef b;
  const double near = pass_power(r, b, 0.5, 0.35), far = pass_power(r, b, 1.0, 0.35);
  EXPECT_GT(near, 0.0);
  EXPECT_LT(near, far);
  EXPECT_EQ(pass_power(r, b, 10.0, 0.35), 1.0);
}

TEST(WithBall, TurnKeepsTheBallThroughAHalfTurn) {
  sim::Match match(world({{0, 0, 0}}));
  Controllers c(1);
  play(match, c, 0.1, [](const sim::MatchState&) { return false; });
  ASSERT_TRUE(match.state().robots[0].holding);
  c[0].emplace(match.def(), 0, WithBallKind::kTurn, sim::Vec2{-1.0, 0.01}, WithBallDef{},
               match.state());
  play(match, c, 2.0, [&](const sim::MatchState&) { return c[0]->done(); });
  const sim::MatchState& s = match.state();
  EXPECT_TRUE(c[0]->done());
  EXPECT_TRUE(s.robots[0].holding);
  EXPECT_NEAR(std::abs(s.robots[0].pose.heading), kPi, 0.05);
  EXPECT_LT(s.ball.position.x, -0.05);
}

TEST(WithBall, APassReachesAStandingTeammateWhoTrapsIt) {
  // The passer faces +x; the teammate stands 0.8 m away at 60 degrees, facing it.
  const sim::Vec2 mate{0.4, 0.69};
  sim::Match match(world({{0, 0, 0}, {mate.x, mate.y, -2.1}}));
  Controllers c(2);
  play(match, c, 0.1, [](const sim::MatchState&) { return false; });
  c[0].emplace(match.def(), 0, WithBallKind::kPass, mate, WithBallDef{}, match.state());
  c[1].emplace(match.def(), 1, WithBallKind::kReceive, sim::Vec2{}, WithBallDef{}, match.state());
  play(match, c, 4.0, [&](const sim::MatchState&) { return c[1]->done(); });
  const sim::MatchState& s = match.state();
  EXPECT_TRUE(c[0]->kicked());
  EXPECT_TRUE(c[1]->done());
  EXPECT_TRUE(s.robots[1].holding);
  EXPECT_LT(gap(s, 1), 0.005);
}

TEST(WithBall, ReceiveTurnPassCycleIsFast) {
  // A passes to B; B traps the ball, turns 90 degrees with it and passes to C. The cycle is
  // from B's first touch of the ball to B's kick, in physics time.
  sim::Match match(world({{0, 0, 0}, {0.8, 0.0, kPi}, {0.8, 0.8, -kPi / 2}}));
  Controllers c(3);
  play(match, c, 0.1, [](const sim::MatchState&) { return false; });
  c[0].emplace(match.def(), 0, WithBallKind::kPass, sim::Vec2{0.8, 0.0}, WithBallDef{},
               match.state());
  c[1].emplace(match.def(), 1, WithBallKind::kReceive, sim::Vec2{}, WithBallDef{}, match.state());
  play(match, c, 4.0, [&](const sim::MatchState& s) { return gap(s, 1) < 0.002; });
  const std::int64_t touch = match.state().tick;
  play(match, c, 2.0, [&](const sim::MatchState&) { return c[1]->done(); });
  ASSERT_TRUE(match.state().robots[1].holding);
  c[1].emplace(match.def(), 1, WithBallKind::kPass, sim::Vec2{0.8, 0.8}, WithBallDef{},
               match.state());
  c[2].emplace(match.def(), 2, WithBallKind::kReceive, sim::Vec2{}, WithBallDef{}, match.state());
  play(match, c, 2.0, [&](const sim::MatchState&) { return c[1]->kicked(); });
  ASSERT_TRUE(c[1]->kicked());
  const double cycle = static_cast<double>(match.state().tick - touch) * match.def().physics.dt;
  RecordProperty("receive_turn_pass_seconds", std::to_string(cycle));
  std::printf("receive-turn(90 deg)-pass cycle: %.3f s of physics\n", cycle);
  EXPECT_LT(cycle, 0.5);
  play(match, c, 4.0, [&](const sim::MatchState&) { return c[2]->done(); });
  EXPECT_TRUE(match.state().robots[2].holding);
}

TEST(WithBall, DribbleArrivesWithTheBall) {
  sim::Match match(world({{0, 0, 0}}));
  Controllers c(1);
  play(match, c, 0.1, [](const sim::MatchState&) { return false; });
  WithBallDef def;
  def.dribble_distance = 0.5;
  c[0].emplace(match.def(), 0, WithBallKind::kDribble, sim::Vec2{0.3, 0.3}, def, match.state());
  play(match, c, def.timeout, [&](const sim::MatchState&) { return c[0]->done(); });
  const sim::MatchState& s = match.state();
  EXPECT_TRUE(c[0]->done());
  EXPECT_TRUE(s.robots[0].holding);
  EXPECT_NEAR((s.robots[0].pose.position() - sim::Vec2{0.3, 0.3}).norm(), 0.0, 0.03);
}

TEST(WithBall, AShotAtAPostScores) {
  // 1 m in front of the away goal, facing away from it: turn with the ball and shoot.
  sim::Match match(world({{1.0, 0.2, kPi / 2}}));
  Controllers c(1);
  play(match, c, 0.1, [](const sim::MatchState&) { return false; });
  const double post = match.def().field.goal.width / 2 - 0.06;
  c[0].emplace(match.def(), 0, WithBallKind::kShoot,
               sim::Vec2{match.def().field.length / 2 + 0.05, post}, WithBallDef{}, match.state());
  play(match, c, 4.0, [](const sim::MatchState& s) { return s.score[0] > 0; });
  EXPECT_EQ(match.state().score[0], 1);
}

TEST(WithBall, HoldKeepsTheBallAndGivesUpALostOne) {
  sim::Match match(world({{0, 0, 0}}));
  Controllers c(1);
  c[0].emplace(match.def(), 0, WithBallKind::kHold, sim::Vec2{}, WithBallDef{}, match.state());
  play(match, c, 1.0, [](const sim::MatchState&) { return false; });
  EXPECT_TRUE(match.state().robots[0].holding);
  EXPECT_FALSE(c[0]->done());
  // The ball taken away: the action ends.
  match.set_ball({1.0, 1.0});
  play(match, c, 0.5, [&](const sim::MatchState&) { return c[0]->done(); });
  EXPECT_TRUE(c[0]->done());
}

}  // namespace
}  // namespace pitch::agents
