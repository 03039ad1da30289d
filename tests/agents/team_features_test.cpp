// The continuous team-play state (agents/team_features.h) on a hand-set scene, its tile coding,
// and the linear team learners (learning::Trainer over ConfrontationEnv::features): the same
// seed repeats every figure, another seed differs; shared and per-robot learners differ.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>
#include <vector>

#include "agents/confrontation.h"
#include "agents/team_features.h"
#include "learning/linear_sarsa.h"
#include "learning/trainer.h"
#include "sim/match_state.h"

namespace pitch::agents {
namespace {

constexpr double kPi = std::numbers::pi;

// A 2v2 scene: home 0 at (-1, 0) facing +x, home 1 at (-1.5, 0.5) facing +y; away 2 at (0, 0)
// facing -x, away 3 at (1.8, 0); the ball at (-0.5, 0.5), held by nobody.
sim::MatchState scene() {
  sim::MatchState s;
  s.robot_count = 4;
  s.robots[0].pose = {-1.0, 0.0, 0.0};
  s.robots[1].pose = {-1.5, 0.5, kPi / 2};
  s.robots[2].pose = {0.0, 0.0, kPi};
  s.robots[3].pose = {1.8, 0.0, kPi};
  s.ball.position = {-0.5, 0.5};
  return s;
}

TEST(TeamFeatures, HandSetSceneInTheRobotsFrame) {
  const sim::FieldDef field;  // 4.00 x 2.80: goals at x = +-2
  std::vector<double> f(static_cast<std::size_t>(team_feature_count(2)));
  ASSERT_EQ(f.size(), 18u);
  team_features(scene(), field, 2, 0, 3, 0, f);
  EXPECT_EQ(f[kHasBall], 0.0);
  EXPECT_EQ(f[kFlag], 3.0);
  EXPECT_EQ(f[kRoleSlot], 0.0);
  EXPECT_NEAR(f[kBallDistance], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(f[kBallAngle], kPi / 4, 1e-12);  // ahead-left
  EXPECT_NEAR(f[kGoalDistance], 3.0, 1e-12);   // attacked goal (2, 0), straight ahead
  EXPECT_NEAR(f[kGoalAngle], 0.0, 1e-12);
  EXPECT_NEAR(f[kOwnGoalDistance], 1.0, 1e-12);  // own goal (-2, 0), behind
  EXPECT_NEAR(std::abs(f[kOwnGoalAngle]), kPi, 1e-12);
  EXPECT_NEAR(f[kBallX], -0.5, 1e-12);
  EXPECT_NEAR(f[kBallY], 0.5, 1e-12);
  // Nearest opponent to the ball: robot 2 at sqrt(0.5); the robot is as near: race 0.
  EXPECT_NEAR(f[kRace], 0.0, 1e-12);
  // Teammate 1 at (-0.5, +0.5) relative: sqrt(0.5), 135 degrees left.
  EXPECT_NEAR(f[kFirstMate], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(f[kFirstMate + 1], 3 * kPi / 4, 1e-12);
  // Opponents nearest first: robot 2 at 1 m ahead, robot 3 at 2.8 m ahead.
  EXPECT_NEAR(f[kFirstMate + 2], 1.0, 1e-12);
  EXPECT_NEAR(f[kFirstMate + 3], 0.0, 1e-12);
  EXPECT_NEAR(f[kFirstMate + 4], 2.8, 1e-12);
  EXPECT_NEAR(f[kFirstMate + 5], 0.0, 1e-12);
}

TEST(TeamFeatures, AwayRobotSeesTheMirroredField) {
  const sim::FieldDef field;
  sim::MatchState s = scene();
  s.possession = {2, 1};  // robot 2 holds the ball
  std::vector<double> f(18);
  team_features(s, field, 2, 2, 0, 0, f);
  EXPECT_EQ(f[kHasBall], 1.0);
  EXPECT_NEAR(f[kGoalDistance], 2.0, 1e-12);  // attacks (-2, 0), straight ahead (facing -x)
  EXPECT_NEAR(f[kGoalAngle], 0.0, 1e-12);
  EXPECT_NEAR(f[kBallX], 0.5, 1e-12);  // mirrored: attacking toward +x
  EXPECT_NEAR(f[kBallY], -0.5, 1e-12);
  EXPECT_NEAR(f[kFirstMate], 1.8, 1e-12);  // teammate 3 behind it
  EXPECT_NEAR(std::abs(f[kFirstMate + 1]), kPi, 1e-12);
  // The nearest opponent to the ball is robot 0 (sqrt(0.5)), robot 2 is as near: race 0.
  EXPECT_NEAR(f[kRace], 0.0, 1e-12);
}

TEST(TeamFeatures, TileCodingSeparatesWithBallStatesAndRoles) {
  const TeamTiles tiles;
  const learning::TileCodingSpec c = team_tile_coding(2, kTeamActions, tiles);
  EXPECT_EQ(c.num_variables, 18);
  ASSERT_EQ(c.groups.size(), 16u);  // (flag, role) and 15 continuous variables
  learning::TileCoder coder(c);
  EXPECT_EQ(coder.tiles_per_point(), 16 * tiles.tilings);
  std::vector<double> f(18);
  team_features(scene(), sim::FieldDef{}, 2, 0, 3, 0, f);
  std::vector<std::uint32_t> free_ball, with_ball;
  coder.tiles(f.data(), 0, free_ball);
  f[kHasBall] = 1;
  f[kFlag] = 0;
  coder.tiles(f.data(), 0, with_ball);
  std::sort(free_ball.begin(), free_ball.end());
  std::sort(with_ball.begin(), with_ball.end());
  std::vector<std::uint32_t> common;
  std::set_intersection(free_ball.begin(), free_ball.end(), with_ball.begin(), with_ball.end(),
                        std::back_inserter(common));
  EXPECT_TRUE(common.empty());  // no weight shared between the two (hash collisions aside)
}

// The shipped 2v2 world's physics with a dribbler and kicker on every robot, the contest rule.
sim::WorldDef dribbler_world() {
  sim::WorldDef w;
  w.ball.restitution = 0.1;
  w.referee.possession_gap = 0.03;
  w.referee.contest_by_dribbler = true;
  sim::RobotDef r;
  r.kicker = {.enabled = true, .impulse = 0.05};
  r.dribbler.enabled = true;
  w.teams[0].robots.push_back(r);
  w.teams[1].robots.push_back(r);
  return w;
}

std::unique_ptr<learning::Trainer> linear_trainer(const ConfrontationDef& def, bool shared,
                                                  std::uint64_t seed) {
  learning::LearnerConfig c;
  c.algo = learning::Algorithm::SarsaLambda;
  c.alpha = learning::Schedule::alpha(0.1);
  c.gamma = 0.95;
  c.lambda = 0.5;
  c.epsilon = learning::Schedule::epsilon(0.2);
  const sim::WorldDef w = dribbler_world();
  return std::make_unique<learning::Trainer>(
      c,
      learning::MultiAgentFactory([w, def] { return std::make_unique<ConfrontationEnv>(w, def); }),
      team_tile_coding(def.team_size, kTeamActions, def.tiles), shared, seed);
}

// Every figure of three short episodes, the final physics hash and a sum of the weights.
std::vector<double> run(std::uint64_t seed, bool shared) {
  ConfrontationDef d;
  d.max_decisions = 40;
  d.guard = true;
  auto t = linear_trainer(d, shared, seed);
  std::vector<double> out;
  for (int e = 0; e < 3; ++e) {
    const auto r = t->run_episode();
    for (const auto& [name, v] : r.extra) out.push_back(v);
  }
  const auto& env = static_cast<ConfrontationEnv&>(t->multi_environment());
  out.push_back(static_cast<double>(sim::hash_state(env.match().state()) >> 12));
  for (int i = 0; i < t->num_team_learners(); ++i)
    out.push_back(t->team_learner(i).weights().sum());
  return out;
}

TEST(TeamFeatures, LinearTeamTrainingRepeatsBySeed) {
  const std::vector<double> a = run(5, false);
  EXPECT_EQ(a, run(5, false));
  EXPECT_NE(a, run(6, false));
  EXPECT_NE(a, run(5, true));
}

// The shipped 2v2 world's learner and rewards (worlds/confrontation_2v2.yaml), trained for 120
// episodes instead of 800: its greedy team beats the random-action team on the same 10
// evaluation kick-offs (summed goal difference; a random team loses by about 2.5 per episode).
TEST(TeamFeatures, AShortLinearTrainingBeatsTheRandomTeam) {
  ConfrontationDef d;
  d.guard = true;
  d.rewards.steal = 0.0;
  d.rewards.lost = 0.0;
  d.rewards.possession = 0.3;
  learning::LearnerConfig c;
  c.algo = learning::Algorithm::SarsaLambda;
  c.alpha = learning::Schedule::alpha(0.2);
  c.gamma = 0.95;
  c.lambda = 0.7;
  c.epsilon = learning::Schedule::decaying(learning::ScheduleOf::Epsilon, 0.2, 0.05, 120,
                                           learning::ScheduleDecay::Linear);
  const sim::WorldDef w = dribbler_world();
  learning::Trainer t(
      c, learning::MultiAgentFactory([w, d] { return std::make_unique<ConfrontationEnv>(w, d); }),
      team_tile_coding(d.team_size, kTeamActions, d.tiles), true, 7);
  t.train(120);
  ConfrontationEnv env(w, d);
  std::vector<double> x(static_cast<std::size_t>(env.num_variables())), q;
  const TeamChooser greedy = [&](std::size_t k, learning::Rng& rng) {
    env.features(static_cast<int>(k), x);
    t.team_learner(t.team_learner_of(static_cast<int>(k))).values(x.data(), q);
    return learning::argmax_random_tie(q.data(), env.num_actions(), rng);
  };
  int learned = 0, random = 0;
  for (int e = 0; e < 10; ++e) {
    learning::Rng a(1000 + e), b(1000 + e);  // the same kick-off for both teams
    const TeamEvaluation g = evaluate_team(env, TeamPolicy::kGreedy, greedy, a);
    const TeamEvaluation r = evaluate_team(env, TeamPolicy::kRandom, greedy, b);
    learned += g.goals_home - g.goals_away;
    random += r.goals_home - r.goals_away;
  }
  std::printf("10 kick-offs after 120 episodes: goal difference learned %+d, random %+d\n", learned,
              random);
  EXPECT_GT(learned, random);
}

TEST(TeamFeatures, SharedLearnerIsOnePerTeam) {
  ConfrontationDef d;
  d.max_decisions = 5;
  EXPECT_EQ(linear_trainer(d, true, 1)->num_team_learners(), 1);
  EXPECT_EQ(linear_trainer(d, false, 1)->num_team_learners(), 2);
  const auto t = linear_trainer(d, true, 1);
  EXPECT_EQ(t->team_learner_of(0), t->team_learner_of(1));
}

}  // namespace
}  // namespace pitch::agents
