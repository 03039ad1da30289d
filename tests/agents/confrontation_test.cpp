// Team play: role assignment with hysteresis and determinism of multi-agent training.
#include <gtest/gtest.h>

#include "agents/confrontation.h"
#include "learning/trainer.h"

namespace pitch::agents {
namespace {

sim::WorldDef team_world() {
  sim::WorldDef w;
  w.ball.restitution = 0.1;
  w.referee.possession_gap = 0.03;
  w.teams[0].robots.emplace_back();
  w.teams[1].robots.emplace_back();
  return w;
}

/// A team trainer of `def` (SARSA, or optimized SARSA when `share`) through the one training loop.
std::unique_ptr<learning::Trainer> team_trainer(const ConfrontationDef& def, std::uint64_t seed,
                                                bool share, double epsilon = 0.1) {
  learning::LearnerConfig c;
  c.algo = share ? learning::Algorithm::OptimizedSarsa : learning::Algorithm::Sarsa;
  c.alpha = learning::AlphaSchedule::constant(0.2);
  c.gamma = 0.95;
  c.epsilon = learning::EpsilonSchedule::constant(epsilon);
  const sim::WorldDef w = team_world();
  return std::make_unique<learning::Trainer>(c, learning::MultiAgentFactory([w, def] {
                                               return std::make_unique<ConfrontationEnv>(w, def);
                                             }),
                                             seed);
}

double metric(const learning::EpisodeRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.extra)
    if (n == name) return v;
  ADD_FAILURE() << "no metric " << name;
  return 0.0;
}

std::vector<double> run(std::uint64_t seed, bool share) {
  ConfrontationDef d;
  d.max_decisions = 20;
  auto t = team_trainer(d, seed, share);
  std::vector<double> out;
  for (int e = 0; e < 3; ++e) {
    const auto r = t->run_episode();
    out.insert(out.end(), {metric(r, "possession_ratio_home"), metric(r, "steal_ratio_home"),
                           metric(r, "return_home"), metric(r, "physics_steps")});
  }
  out.push_back(std::get<learning::QTable>(t->q(0)).value(0, 0));
  return out;
}

TEST(TeamTraining, SameSeedRepeatsDifferentSeedsDiffer) {
  EXPECT_EQ(run(3, true), run(3, true));
  EXPECT_NE(run(3, true), run(4, true));
}

TEST(ConfrontationEnv, RatiosAndStealRewardsFollowTheReferee) {
  ConfrontationDef d;
  d.max_decisions = 150;
  auto t = team_trainer(d, 7, false, 1.0);  // random play: plenty of duels
  auto& env = static_cast<ConfrontationEnv&>(t->multi_environment());
  int steals_seen = 0;
  for (int e = 0; e < 4; ++e) {
    t->run_episode();
    const sim::RefereeRecord& r = env.match().record();
    const double both = r.possession_time[0] + r.possession_time[1];
    ASSERT_GT(both, 0.0);
    EXPECT_DOUBLE_EQ(env.possession_ratio(0), r.possession_time[0] / both);
    EXPECT_NEAR(env.possession_ratio(0) + env.possession_ratio(1), 1.0, 1e-12);
    if (r.possessions[1] > 0) {
      EXPECT_DOUBLE_EQ(env.steal_ratio(0), static_cast<double>(r.steals[0]) / r.possessions[1]);
    }
    // Every steal the referee counted was rewarded once to each home learner, no more.
    double steal_reward = 0, lost_reward = 0;
    for (const auto& [name, v] : env.episode().reward_terms) {
      if (name == "reward_steal") steal_reward = v;
      if (name == "reward_lost") lost_reward = v;
    }
    EXPECT_DOUBLE_EQ(steal_reward, d.rewards.steal * 2 * r.steals[0]);
    EXPECT_DOUBLE_EQ(lost_reward, d.rewards.lost * 2 * r.steals[1]);
    steals_seen += r.steals[0] + r.steals[1];
  }
  EXPECT_GT(steals_seen, 0);
}

/// Epochs until home robot 0 holds the ball when every home learner always takes `action`
/// (the scripted team barely moving), or -1 within `limit` epochs.
int epochs_to_possession(ChaseStyle chase, std::uint32_t action, int team_size, int limit) {
  ConfrontationDef d;
  d.team_size = team_size;
  d.chase = chase;
  d.opponent_skill = 0.01;
  d.max_decisions = limit;
  ConfrontationEnv env(team_world(), d);
  learning::Rng rng(5);
  env.reset(rng);
  std::vector<std::uint32_t> a(env.learners().size(), action);
  std::vector<double> rewards;
  for (int e = 0; e < limit; ++e) {
    if (env.match().state().possession.robot == 0) return e;
    env.step(a, rewards);
  }
  return -1;
}

TEST(ConfrontationEnv, CollectingGivesTheLearnerTheBallThroughThePhysics) {
  // Stay is "go for the ball" under chase: collect: the robot gets behind the ball and stops
  // touching it, and the referee gives it control, so with-ball states are reachable.
  const int e = epochs_to_possession(ChaseStyle::kCollect, 0, 2, 40);
  ASSERT_GE(e, 0);
  std::printf("with-ball after %d epochs\n", e);
}

TEST(Roles, NearestIsAttackerWithHysteresis) {
  sim::MatchState s;
  s.robot_count = 2;
  s.ball.position = {0, 0};
  s.robots[0].pose = {0.30, 0, 0};
  s.robots[1].pose = {0.25, 0, 0};
  // Robot 0 was attacker and is only 5 cm farther: it keeps the role.
  auto r = assign_roles(s, {0, 1}, {Role::kAttacker, Role::kDefender}, 0.1);
  EXPECT_EQ(r[0], Role::kAttacker);
  EXPECT_EQ(r[1], Role::kDefender);
  // Without hysteresis the nearer robot takes it.
  r = assign_roles(s, {0, 1}, {Role::kAttacker, Role::kDefender}, 0.0);
  EXPECT_EQ(r[1], Role::kAttacker);
  EXPECT_EQ(r[0], Role::kDefender);
}

}  // namespace
}  // namespace pitch::agents
