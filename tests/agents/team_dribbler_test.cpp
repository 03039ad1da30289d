// Team play with the dribbler: learners whose robots have one play the with-ball actions
// (agents/with_ball.h) through the physics; training is deterministic by seed; a short seeded
// training beats the random-action team on the same kick-offs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "agents/confrontation.h"
#include "learning/trainer.h"
#include "sim/match_state.h"

namespace pitch::agents {
namespace {

// The shipped 2v2 world's physics with a dribbler and kicker on every robot and the
// contest-by-dribbler rule.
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

// The shipped world's learner: SARSA, alpha 0.2, gamma 0.95, epsilon 0.2 -> 0.05 over 300
// episodes.
std::unique_ptr<learning::Trainer> trainer(const ConfrontationDef& def, std::uint64_t seed) {
  learning::LearnerConfig c;
  c.algo = learning::Algorithm::Sarsa;
  c.alpha = learning::Schedule::alpha(0.2);
  c.gamma = 0.95;
  c.epsilon = learning::Schedule::decaying(learning::ScheduleOf::Epsilon, 0.2, 0.05, 300,
                                           learning::ScheduleDecay::Linear);
  const sim::WorldDef w = dribbler_world();
  return std::make_unique<learning::Trainer>(c, learning::MultiAgentFactory([w, def] {
                                               return std::make_unique<ConfrontationEnv>(w, def);
                                             }),
                                             seed);
}

// Every figure of three short episodes and the final physics state's hash.
std::vector<double> run(std::uint64_t seed) {
  ConfrontationDef d;
  d.max_decisions = 40;
  auto t = trainer(d, seed);
  std::vector<double> out;
  for (int e = 0; e < 3; ++e) {
    const auto r = t->run_episode();
    for (const auto& [name, v] : r.extra) out.push_back(v);
  }
  const auto& env = static_cast<ConfrontationEnv&>(t->multi_environment());
  out.push_back(static_cast<double>(sim::hash_state(env.match().state()) >> 12));
  return out;
}

TEST(TeamDribbler, SameSeedRepeatsDifferentSeedsDiffer) {
  const std::vector<double> a = run(5);
  EXPECT_EQ(a, run(5));
  EXPECT_NE(a, run(6));
}

TEST(TeamDribbler, GoingForTheBallPlaysWithTheBall) {
  // The always-action-0 team: collects the ball, grips it and shoots; a share of its decisions
  // is taken with the ball, far above the few percent of the walk-round actions.
  ConfrontationDef d;
  d.max_decisions = 150;
  ConfrontationEnv env(dribbler_world(), d);
  learning::QTable q(env.num_states(), env.num_actions(), 0.0f);
  const learning::AnyQTable any = q;
  const std::vector<const learning::AnyQTable*> tables = {&any, &any};
  learning::Rng rng(11);
  double share = 0.0;
  int holding_steps = 0;
  for (int e = 0; e < 3; ++e) {
    env.set_record_every(1);
    share += evaluate_team(env, TeamPolicy::kChase, tables, rng).with_ball_share / 3;
    for (const sim::MatchState& s : env.recorded()) holding_steps += s.robots[0].holding;
  }
  EXPECT_GT(share, 0.10);
  EXPECT_GT(holding_steps, 100);
}

TEST(TeamDribbler, GuardTakesTheOwnGoalLine) {
  // With `guard`, action 3 without the ball runs the keeper's controller on the own goal line;
  // without it, action 3 is the grid move one area toward the own goal.
  const sim::WorldDef w = dribbler_world();
  for (bool guard : {true, false}) {
    SCOPED_TRACE(guard ? "guard" : "grid move");
    ConfrontationDef d;
    d.guard = guard;
    ConfrontationEnv env(w, d);
    learning::Rng rng(3);
    env.reset(rng);
    std::vector<double> rewards;
    for (int e = 0; e < 10; ++e) env.step({0, 3}, rewards);  // robot 0 goes for the ball
    const sim::Pose p = env.match().state().robots[1].pose;  // the home robot farther back
    const double line = -w.field.length / 2 + d.keeper.line_offset;
    if (guard) {
      EXPECT_NEAR(p.x, line, 0.03);  // the keeper drives back when 8 cm off
      EXPECT_LE(std::abs(p.y), w.field.goal.width / 2);
    } else {
      EXPECT_GT(p.x, line + 0.1);
    }
  }
}

TEST(TeamDribbler, ChasingAttackerAndGuardingDefenderBeatChasingAlone) {
  // The hand policy the guard action makes possible: the attacker goes for the ball (action 0,
  // and with the ball its action 0, the shot), the defender guards the goal (action 3) unless it
  // holds the ball. On the same 50 kick-offs it scores more per conceded goal than the chase
  // baseline (both robots always action 0): the action set has a winning team policy.
  ConfrontationDef d;
  d.guard = true;
  ConfrontationEnv env(dribbler_world(), d);
  double diff[2] = {0, 0};
  constexpr int kEpisodes = 50;
  for (int policy = 0; policy < 2; ++policy) {
    for (int e = 0; e < kEpisodes; ++e) {
      learning::Rng rng(1000 + e);  // episode e starts from the same kick-off for both
      env.reset(rng);
      std::vector<double> rewards;
      bool done = false;
      while (!done) {
        std::vector<std::uint32_t> a(2, 0);
        for (int k = 0; k < 2; ++k)
          if (policy == 1 && env.role(k) == Role::kDefender &&
              env.match().state().possession.robot != k)
            a[static_cast<std::size_t>(k)] = 3;
        done = env.step(a, rewards);
      }
      diff[policy] += env.episode().goals[0] - env.episode().goals[1];
    }
  }
  std::printf("goal difference per episode over %d kick-offs: chase %+.3f, chase + guard %+.3f\n",
              kEpisodes, diff[0] / kEpisodes, diff[1] / kEpisodes);
  EXPECT_GT(diff[1], diff[0]);
  EXPECT_GT(diff[1], 0.0);
}

TEST(TeamDribbler, AShortTrainingBeatsTheRandomTeam) {
  ConfrontationDef d;
  auto t = trainer(d, 1);
  for (int e = 0; e < 100; ++e) t->run_episode();
  auto& env = static_cast<ConfrontationEnv&>(t->multi_environment());
  std::vector<const learning::AnyQTable*> tables;
  for (int k = 0; k < env.num_agents(); ++k) tables.push_back(&t->q(k));
  double greedy = 0.0, random = 0.0;
  constexpr int kEpisodes = 10;
  for (TeamPolicy p : {TeamPolicy::kGreedy, TeamPolicy::kRandom}) {
    for (int e = 0; e < kEpisodes; ++e) {
      learning::Rng rng(99 + e);  // episode e starts from the same kick-off for both
      const TeamEvaluation v = evaluate_team(env, p, tables, rng);
      (p == TeamPolicy::kGreedy ? greedy : random) += v.goals_home - v.goals_away;
    }
  }
  std::printf("goal difference over %d episodes: greedy %+.0f, random %+.0f\n", kEpisodes, greedy,
              random);
  EXPECT_GT(greedy, random);
}

}  // namespace
}  // namespace pitch::agents
