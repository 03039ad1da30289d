// Shooting against a goalkeeper: the (s1, s2) buckets at every edge, the possession geometry,
// the keeper on the physics, and a short training whose greedy shooter beats a random one.
#include <gtest/gtest.h>

#include <array>
#include <numbers>

#include "agents/goalkeeper.h"
#include "agents/possession_state.h"
#include "agents/shoot.h"
#include "agents/shoot_eval.h"
#include "learning/trainer.h"
#include "sim/match.h"

namespace pitch::agents {
namespace {

TEST(PossessionBuckets, AngleEdges) {
  const PossessionBuckets b;
  const struct {
    double deg;
    int bucket;
  } cases[] = {{0, 0},  {14.999, 0}, {15, 1}, {29.9, 1}, {30, 2}, {44.9, 2}, {45, 3}, {59.9, 3},
               {60, 4}, {74.9, 4},   {75, 5}, {89.9, 5}, {90, 5}, {120, 5},  {180, 5}};
  for (const auto& c : cases) EXPECT_EQ(angle_bucket(b, c.deg), c.bucket) << c.deg;
  EXPECT_EQ(num_angle_buckets(b), 6);
}

TEST(PossessionBuckets, DistanceEdges) {
  const PossessionBuckets b;
  const struct {
    double cm;
    int bucket;
  } cases[] = {{0, 0},   {39.99, 0}, {40, 1},  {79.9, 1},  {80, 2},  {119.9, 2},
               {120, 3}, {159.9, 3}, {160, 4}, {199, 4},   {200, 5}, {239, 5},
               {240, 6}, {299, 6},   {300, 7}, {399.9, 7}, {400, 8}, {1000, 8}};
  for (const auto& c : cases) EXPECT_EQ(distance_bucket(b, c.cm), c.bucket) << c.cm;
  EXPECT_EQ(num_possession_states(b), 54u);
}

TEST(PossessionBuckets, CustomEdgesAndValidation) {
  PossessionBuckets b;
  b.angle_deg = {45};
  b.distance_cm = {100, 200};
  EXPECT_EQ(angle_bucket(b, 44), 0);
  EXPECT_EQ(angle_bucket(b, 90), 1);
  EXPECT_EQ(distance_bucket(b, 150), 1);
  EXPECT_EQ(num_possession_states(b), 6u);
  b.angle_deg = {30, 30};
  EXPECT_THROW(validate(b), std::invalid_argument);
  b.angle_deg = {};
  EXPECT_THROW(validate(b), std::invalid_argument);
}

TEST(PossessionView, Geometry) {
  const PossessionBuckets b;
  const struct {
    sim::Vec2 ball, keeper;
    double a_low, a_high;
    int open;
    double r_cm;
  } cases[] = {
      // Ball straight in front of the centre, keeper on the centre: both posts at atan(0.2/1).
      {{1.0, 0.0}, {2.0, 0.0}, 11.3099, 11.3099, 1, 100.0},
      // Keeper on the lower post: the whole mouth is open above.
      {{1.0, 0.0}, {2.0, -0.2}, 0.0, 22.6199, 1, 101.98},
      // Keeper on the upper post: open side down.
      {{1.0, 0.0}, {2.0, 0.2}, 22.6199, 0.0, -1, 101.98},
      // Ball beside the goal line, keeper 40 cm in front of it: exactly 90 degrees, r = 40 cm.
      {{2.0, -0.6}, {1.6, -0.6}, 90.0, 90.0, 1, 40.0},
  };
  for (const auto& c : cases) {
    const PossessionView v = possession_view(b, c.ball, c.keeper, {2.0, 0.0}, 0.4);
    EXPECT_NEAR(v.a_low_deg, c.a_low, 1e-3);
    EXPECT_NEAR(v.a_high_deg, c.a_high, 1e-3);
    EXPECT_EQ(v.open_side, c.open);
    EXPECT_NEAR(v.r_cm, c.r_cm, 0.01);
    EXPECT_EQ(v.s1, angle_bucket(b, v.a_max_deg));
    EXPECT_EQ(v.s2, distance_bucket(b, v.r_cm));
    EXPECT_EQ(v.index, static_cast<std::uint32_t>(v.s1 * 9 + v.s2));
  }
  EXPECT_NEAR(angle_at_deg({0, 0}, {1, 0}, {0, 1}), 90.0, 1e-9);
  EXPECT_EQ(angle_at_deg({0, 0}, {0, 0}, {0, 1}), 0.0);
}

sim::WorldDef keeper_world() {
  sim::WorldDef w;
  w.ball.restitution = 0.1;
  w.teams[1].robots.emplace_back();
  w.referee.reset_on_goal = false;
  return w;
}

/// Shoots the ball from `from` at `velocity` against a keeper starting at the y of `keeper_y`;
/// returns true if it scores within 3 s.
bool shot_scores(const GoalkeeperDef& def, sim::Vec2 from, sim::Vec2 velocity, double keeper_y) {
  const sim::WorldDef w = keeper_world();
  sim::Match m(w);
  Goalkeeper keeper(w, 0, 1, def);
  m.set_robot_pose(0, keeper.start_pose(keeper_y));
  m.set_ball(from, velocity);
  std::array<sim::WheelCommand, 1> cmd{};
  for (int i = 0; i < 180; ++i) {
    cmd[0] = keeper.command(m.state());
    const sim::MatchState& s = m.step(cmd);
    EXPECT_EQ(s.fault, sim::Fault::kNone);
    if (s.score[0] > 0) return true;
  }
  return false;
}

TEST(Goalkeeper, StopsASlowStraightShotAtTheCentre) {
  GoalkeeperDef def;
  EXPECT_FALSE(shot_scores(def, {1.0, 0.0}, {0.8, 0.0}, 0.0));
}

TEST(Goalkeeper, ConcedesTheFarPostWhenItReactsTooLate) {
  // Two equally quick keepers; only the reaction delay differs.
  GoalkeeperDef alert;
  alert.reaction_delay = 0.0;
  alert.speed = 1.5;
  alert.gain = 30.0;
  GoalkeeperDef late = alert;
  late.reaction_delay = 1.0;
  // From the lower side at the upper post: the keeper stands at the lower post's side.
  const sim::Vec2 from{1.2, -0.5}, post{2.0, 0.14};
  const sim::Vec2 d = post - from;
  const sim::Vec2 v = (1.6 / d.norm()) * d;
  EXPECT_TRUE(shot_scores(late, from, v, from.y));
  // The alert keeper stops the same shot: the delay is what let it in.
  EXPECT_FALSE(shot_scores(alert, from, v, from.y));
}

TEST(Goalkeeper, FollowsTheBallWithinTheMouth) {
  const sim::WorldDef w = keeper_world();
  sim::Match m(w);
  GoalkeeperDef def;
  Goalkeeper keeper(w, 0, 1, def);
  m.set_robot_pose(0, keeper.start_pose(0.0));
  m.set_ball({1.0, 1.0});  // far above the mouth: the keeper goes to the upper limit
  std::array<sim::WheelCommand, 1> cmd{};
  for (int i = 0; i < 120; ++i) {
    cmd[0] = keeper.command(m.state());
    m.step(cmd);
  }
  const sim::Pose p = m.state().robots[0].pose;
  EXPECT_NEAR(p.y, keeper.max_y(), 0.01);
  EXPECT_NEAR(p.x, keeper.line_x(), 0.02);
}

sim::WorldDef shoot_world() {
  sim::WorldDef w = keeper_world();
  w.teams[0].robots.emplace_back();
  w.teams[0].robots[0].kicker.enabled = true;
  w.referee.possession_gap = 0.03;
  return w;
}

TEST(ShootEnv, StartsWithTheBallAndShotsAreKickedByPhysics) {
  ShootEnv env(shoot_world(), ShootDef{}, 1);
  learning::Rng rng(3);
  const std::uint32_t s = env.reset(rng);
  EXPECT_TRUE(env.has_ball());
  EXPECT_GE(s, env.possession_base());
  const sim::Vec2 ball0 = env.match().state().ball.position;
  const learning::Step st = env.step(static_cast<std::uint32_t>(ShootAction::kShootOpen), rng);
  EXPECT_TRUE(st.terminal || st.truncated || !env.has_ball());
  EXPECT_EQ(env.episode().shots, 1);
  EXPECT_GT((env.match().state().ball.position - ball0).norm(), 0.2);  // the ball travelled
  EXPECT_GT(env.ball_path().size(), 10u);
}

TEST(ShootEnv, DribbleKeepsTheBallAndMovesIt) {
  ShootEnv env(shoot_world(), ShootDef{}, 0);
  learning::Rng rng(5);
  env.reset(rng);
  const sim::Vec2 ball0 = env.match().state().ball.position;
  env.step(static_cast<std::uint32_t>(ShootAction::kDribbleUp), rng);
  const sim::Vec2 ball1 = env.match().state().ball.position;
  EXPECT_GT(ball1.y - ball0.y, 0.15);
  EXPECT_TRUE(env.has_ball());
}

TEST(ShootTraining, GreedyShooterBeatsRandomOnFixedPlacements) {
  const sim::WorldDef w = shoot_world();
  const ShootDef def;
  learning::LearnerConfig c;
  c.algo = learning::Algorithm::Sarsa;
  c.alpha = learning::Schedule::alpha(0.2);
  c.gamma = 0.95;
  c.epsilon = learning::Schedule::epsilon(0.2);
  learning::Trainer t(
      c, [&] { return std::make_unique<ShootEnv>(w, def, 0); }, 11);
  t.train(250);
  ShootEnv env(w, def, 0);
  const auto greedy = evaluate_shooter(env, ShooterPolicy::kGreedy, &t.q(0), 40, 99);
  const auto random = evaluate_shooter(env, ShooterPolicy::kRandom, nullptr, 40, 99);
  EXPECT_GT(greedy.goal_rate, random.goal_rate + 0.2)
      << "greedy " << greedy.goal_rate << " random " << random.goal_rate;
}

}  // namespace
}  // namespace pitch::agents
