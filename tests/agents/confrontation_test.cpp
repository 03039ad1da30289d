// Team play: roles by team size and with hysteresis, the with-ball path through the physics,
// the baselines' kick-offs and determinism of multi-agent training.
#include <gtest/gtest.h>

#include <set>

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
  c.alpha = learning::Schedule::alpha(0.2);
  c.gamma = 0.95;
  c.epsilon = learning::Schedule::epsilon(epsilon);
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

TEST(ConfrontationEnv, CollectingGivesTheLearnerTheBallThroughThePhysics) {
  // Stay is "go for the ball" under chase: collect: the robot gets behind the ball and stops
  // touching it, and the referee gives it control, so with-ball states are reachable (1v1 and
  // 2v2); the with-ball decision it then takes is counted.
  for (int team_size : {1, 2}) {
    ConfrontationDef d;
    d.team_size = team_size;
    d.opponent_skill = 0.01;
    d.max_decisions = 40;
    ConfrontationEnv env(team_world(), d);
    learning::Rng rng(5);
    env.reset(rng);
    std::vector<std::uint32_t> a(env.learners().size(), 0);
    std::vector<double> rewards;
    int e = 0;
    while (e < 30 && env.match().state().possession.robot != 0) {
      env.step(a, rewards);
      ++e;
    }
    ASSERT_EQ(env.match().state().possession.robot, 0) << "team size " << team_size;
    // Its state now carries the flag "me".
    const AreaGrid grid = make_area_grid(team_world().field, d.grid);
    const sim::Vec2 me = env.match().state().robots[0].pose.position();
    EXPECT_EQ(env.state(0), confrontation_state(grid, team_size, area_of(grid, me),
                                                area_of(grid, env.match().state().ball.position),
                                                PossessionFlag::kMe, env.role(0)));
    EXPECT_EQ(env.episode().with_ball_decisions[0], 0u);
    a[0] = 2;  // dribble toward the goal
    env.step(a, rewards);
    EXPECT_EQ(env.episode().with_ball_decisions[0], 1u);
    EXPECT_EQ(env.episode().learner_decisions[0], static_cast<std::uint64_t>(team_size * (e + 1)));
  }
}

TEST(ConfrontationEnv, RolesFollowTheTeamSize) {
  const AreaGrid grid = make_area_grid(team_world().field, GridDef{6, 4});
  const std::uint32_t a = static_cast<std::uint32_t>(grid.num_areas());
  EXPECT_EQ(confrontation_roles(1), 1);
  EXPECT_EQ(confrontation_roles(2), 2);
  EXPECT_EQ(confrontation_roles(3), 3);
  EXPECT_EQ(confrontation_roles(5), 3);
  for (int n = 1; n <= 4; ++n) {
    ConfrontationDef d;
    d.team_size = n;
    ConfrontationEnv env(team_world(), d);
    EXPECT_EQ(env.num_states(), a * a * 4u * static_cast<std::uint32_t>(confrontation_roles(n)));
  }
  // 2v2: attacker and defender only, numbered densely; a supporter cannot occur.
  EXPECT_THROW(confrontation_state(grid, 2, 0, 0, PossessionFlag::kFree, Role::kSupporter),
               std::invalid_argument);
  EXPECT_THROW(confrontation_state(grid, 1, 0, 0, PossessionFlag::kFree, Role::kDefender),
               std::invalid_argument);
  std::set<std::uint32_t> seen;
  for (int own = 0; own < grid.num_areas(); ++own)
    for (int ball = 0; ball < grid.num_areas(); ++ball)
      for (int f = 0; f < 4; ++f)
        for (Role r : {Role::kAttacker, Role::kDefender})
          seen.insert(confrontation_state(grid, 2, own, ball, static_cast<PossessionFlag>(f), r));
  EXPECT_EQ(seen.size(), a * a * 8u);
  EXPECT_EQ(*seen.rbegin(), a * a * 8u - 1);
  // Every state a 2v2 episode visits is inside the table.
  ConfrontationDef d;
  d.max_decisions = 60;
  auto t = team_trainer(d, 11, false, 1.0);
  auto& env = static_cast<ConfrontationEnv&>(t->multi_environment());
  learning::Rng rng(2);
  env.reset(rng);
  std::vector<std::uint32_t> acts(2);
  std::vector<double> rewards;
  std::set<Role> roles;
  for (int e = 0; e < 60; ++e) {
    for (int r : {0, 1}) {
      EXPECT_LT(env.state(r), env.num_states());
      roles.insert(env.role(r));
    }
    acts = {rng.below(5), rng.below(5)};
    env.step(acts, rewards);
  }
  EXPECT_EQ(roles, (std::set<Role>{Role::kAttacker, Role::kDefender}));
}

TEST(TeamEvaluation, BaselinesMeetTheSameKickOffs) {
  ConfrontationDef d;
  d.max_decisions = 30;
  ConfrontationEnv env(team_world(), d);
  learning::QTable q(env.num_states(), env.num_actions(), 0.0f);
  const learning::AnyQTable any = q;
  const std::vector<const learning::AnyQTable*> tables = {&any, &any};
  std::vector<sim::MatchState> kickoff;
  std::vector<TeamEvaluation> out;
  for (TeamPolicy p : {TeamPolicy::kGreedy, TeamPolicy::kRandom, TeamPolicy::kScripted}) {
    env.set_record_every(1);
    learning::Rng rng(42);
    out.push_back(evaluate_team(env, p, tables, rng));
    ASSERT_FALSE(env.recorded().empty());
    kickoff.push_back(env.recorded().front());
  }
  for (std::size_t i = 1; i < kickoff.size(); ++i) {
    EXPECT_EQ(kickoff[i].ball.position.x, kickoff[0].ball.position.x);
    EXPECT_EQ(kickoff[i].ball.position.y, kickoff[0].ball.position.y);
    for (int r = 0; r < 4; ++r) {
      EXPECT_EQ(kickoff[i].robots[r].pose.x, kickoff[0].robots[r].pose.x);
      EXPECT_EQ(kickoff[i].robots[r].pose.y, kickoff[0].robots[r].pose.y);
    }
  }
  // The scripted home team really plays: its robots end elsewhere than the learners'.
  const sim::MatchState end_scripted = env.match().state();
  learning::Rng rng(42);
  evaluate_team(env, TeamPolicy::kGreedy, tables, rng);
  EXPECT_NE(env.match().state().robots[0].pose.x, end_scripted.robots[0].pose.x);
  // And the mode does not stick: a later greedy episode is the same as the first.
  EXPECT_EQ(env.match().state().robots[0].pose.x, [&] {
    learning::Rng again(42);
    evaluate_team(env, TeamPolicy::kGreedy, tables, again);
    return env.match().state().robots[0].pose.x;
  }());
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
