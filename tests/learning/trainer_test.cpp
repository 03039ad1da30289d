// The generic training loop: determinism, entities and sharing, checkpoints, TD(0), config checks.
#include "learning/trainer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "learning/gridworld.h"
#include "two_state_mdp.h"

namespace pitch::learning {
namespace {

EnvironmentFactory windy() {
  return [] { return std::make_unique<Gridworld>(windy_gridworld_spec()); };
}

LearnerConfig book_config(Algorithm algo) {
  LearnerConfig c;
  c.algo = algo;
  c.alpha = Schedule::alpha(0.5);
  c.gamma = 1.0;
  c.epsilon = Schedule::epsilon(0.1);
  return c;
}

std::vector<EpisodeRecord> run(Trainer& t, int episodes) {
  std::vector<EpisodeRecord> out;
  t.train(episodes, [&](const EpisodeRecord& r) { out.push_back(r); });
  return out;
}

/// A record's figures, for equality checks.
std::vector<double> figures(const std::vector<EpisodeRecord>& records) {
  std::vector<double> f;
  for (const auto& r : records) {
    f.insert(f.end(), {double(r.episode), double(r.steps), r.ret, double(r.success), r.epsilon,
                       r.mean_steps, r.mean_return, r.success_rate});
    for (const auto& [name, value] : r.extra) f.push_back(value);
  }
  return f;
}

const QTable& dense(const Trainer& t, int i) {
  return std::get<QTable>(t.q(i));
}

bool same_values(const QTable& a, const QTable& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.data()[i] != b.data()[i]) return false;
  return true;
}

TEST(Trainer, SameSeedRepeatsAndDifferentSeedsDiffer) {
  for (Algorithm algo :
       {Algorithm::Sarsa, Algorithm::QLearning, Algorithm::OptimizedSarsa, Algorithm::Td0}) {
    Trainer a(book_config(algo), windy(), 11), b(book_config(algo), windy(), 11),
        c(book_config(algo), windy(), 12);
    const auto ra = run(a, 30), rb = run(b, 30), rc = run(c, 30);
    EXPECT_EQ(figures(ra), figures(rb)) << to_string(algo);
    EXPECT_NE(figures(ra), figures(rc)) << to_string(algo);
    EXPECT_TRUE(same_values(dense(a, 0), dense(b, 0)));
    EXPECT_FALSE(same_values(dense(a, 0), dense(c, 0)));
  }
}

TEST(Trainer, RecordsEpisodeStepsReturnSuccessEpsilonAndEnvMetrics) {
  LearnerConfig c = book_config(Algorithm::Sarsa);
  c.epsilon = Schedule::decaying(ScheduleOf::Epsilon, 0.5, 0.1, 4, ScheduleDecay::Linear);
  Trainer t(
      c, [] { return std::make_unique<Gridworld>(cliff_walking_spec()); }, 3);
  const auto records = run(t, 6);
  ASSERT_EQ(records.size(), 6u);
  EXPECT_EQ(t.episode(), 6u);
  std::uint64_t steps = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    EXPECT_EQ(r.episode, i);
    EXPECT_DOUBLE_EQ(r.epsilon, c.epsilon.at(i));
    EXPECT_TRUE(r.success);
    ASSERT_EQ(r.extra.size(), 1u);
    EXPECT_EQ(r.extra[0].first, "cliff_falls");
    // Return = -steps - 99 * falls (each fall costs -100 instead of -1).
    EXPECT_DOUBLE_EQ(r.ret, -double(r.steps) - 99.0 * r.extra[0].second);
    EXPECT_DOUBLE_EQ(r.mean_return, r.ret);  // K = 1
    steps += r.steps;
  }
  EXPECT_EQ(t.total_steps(), steps);
}

TEST(Trainer, OptimizedSarsaWithOneEntityIsSarsa) {
  LearnerConfig opt = book_config(Algorithm::OptimizedSarsa);
  opt.entities = 1;
  Trainer a(opt, windy(), 5), b(book_config(Algorithm::Sarsa), windy(), 5);
  EXPECT_EQ(a.num_entities(), 1);
  EXPECT_EQ(figures(run(a, 20)), figures(run(b, 20)));
}

TEST(Trainer, OptimizedSarsaEntitiesUseTheirOwnStreamsAndShare) {
  LearnerConfig opt = book_config(Algorithm::OptimizedSarsa);
  opt.entities = 4;
  opt.beta = 0.0;  // no sharing: entity 0 is exactly a SARSA learner on stream 0
  Trainer isolated(opt, windy(), 9), sarsa(book_config(Algorithm::Sarsa), windy(), 9);
  EXPECT_EQ(isolated.num_entities(), 4);
  const auto ri = run(isolated, 20), rs = run(sarsa, 20);
  for (std::size_t i = 0; i < ri.size(); ++i) {
    EXPECT_EQ(ri[i].steps, rs[i].steps);
    EXPECT_DOUBLE_EQ(ri[i].ret, rs[i].ret);
  }
  EXPECT_TRUE(same_values(dense(isolated, 0), dense(sarsa, 0)));
  EXPECT_FALSE(same_values(dense(isolated, 0), dense(isolated, 1)));  // own seed streams
  EXPECT_NE(figures(ri), figures(rs));  // the group means differ from entity 0

  opt.beta = 1.0;
  Trainer shared(opt, windy(), 9);
  const auto rsh = run(shared, 20);
  EXPECT_NE(rsh[5].steps + rsh[6].steps + rsh[7].steps, rs[5].steps + rs[6].steps + rs[7].steps);
}

TEST(Trainer, ChargeAtBetaZeroIsSarsasAndSharingIsChargedEveryCopy) {
  // Issue 23: at beta 0 actor 0 learns from its own copy alone and is SARSA bit for bit, so it
  // is charged SARSA's environment steps, not its peers' copies; at beta > 0 every copy's
  // experience reaches its table and every copy is charged.
  LearnerConfig opt = book_config(Algorithm::OptimizedSarsa);
  opt.entities = 4;
  opt.beta = 0.0;
  Trainer isolated(opt, windy(), 9), sarsa(book_config(Algorithm::Sarsa), windy(), 9);
  const auto ri = run(isolated, 20), rs = run(sarsa, 20);
  std::uint64_t all_copies = 0;
  for (std::size_t i = 0; i < ri.size(); ++i) {
    EXPECT_EQ(ri[i].env_steps, rs[i].env_steps) << "episode " << i;
    EXPECT_EQ(ri[i].env_steps, ri[i].steps);
    all_copies += static_cast<std::uint64_t>(std::llround(ri[i].mean_steps * 4));
  }
  EXPECT_GT(all_copies, 2 * ri.size());  // the peers did run: they are just not charged
  for (const double beta : {0.25, 1.0}) {
    opt.beta = beta;
    Trainer sharing(opt, windy(), 9);
    for (const EpisodeRecord& r : run(sharing, 5))
      EXPECT_EQ(double(r.env_steps), r.mean_steps * 4) << "beta " << beta;
  }
}

TEST(Trainer, OptimizedSarsaSharingOnTheChainByHand) {
  // K = 2 on the one-action chain, alpha 0.5, beta 0.5 (peer step 0.25), gamma 1, lockstep:
  //   e0 0->1 r1: Q0(0) = 0.5;                       peer Q1(0) = 0.25
  //   e1 0->1 r1: Q1(0) = 0.25 + 0.5 (1 - 0.25) = 0.625; peer Q0(0) = 0.5 + 0.25 (1 - 0.5) = 0.625
  //   e0 1->T r2: Q0(1) = 1;                         peer Q1(1) = 0.5
  //   e1 1->T r2: Q1(1) = 0.5 + 0.5 (2 - 0.5) = 1.25;    peer Q0(1) = 1 + 0.25 (2 - 1) = 1.25
  LearnerConfig c;
  c.algo = Algorithm::OptimizedSarsa;
  c.entities = 2;
  c.beta = 0.5;
  c.alpha = Schedule::alpha(0.5);
  c.gamma = 1.0;
  c.epsilon = Schedule::epsilon(0.0);
  Trainer t(
      c, [] { return std::make_unique<testing::TwoStateChain>(1); }, 1);
  t.run_episode();
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(dense(t, i)(0, 0), 0.625, 1e-6) << i;
    EXPECT_NEAR(dense(t, i)(1, 0), 1.25, 1e-6) << i;
  }
}

TEST(Trainer, OptimizedSarsaWithBetaOneSharesOneTable) {
  // K = 2, beta = 1 on the one-action chain (alpha 0.5, gamma 1, lockstep). K tables would get
  // the same updates in the same order; the one shared table gets each transition once:
  //   e0 0->1 r1: Q(0) = 0.5;  e1 0->1 r1: Q(0) = 0.5 + 0.5 (1 - 0.5) = 0.75
  //   e0 1->T r2: Q(1) = 1;    e1 1->T r2: Q(1) = 1 + 0.5 (2 - 1) = 1.5
  // (per-entity tables: Q0 and Q1 each 0.5, 0.75 and 1, 1.5 — the same values, twice.)
  LearnerConfig c;
  c.algo = Algorithm::OptimizedSarsa;
  c.entities = 2;
  c.beta = 1.0;
  c.alpha = Schedule::alpha(0.5);
  c.gamma = 1.0;
  c.epsilon = Schedule::epsilon(0.0);
  Trainer t(
      c, [] { return std::make_unique<testing::TwoStateChain>(1); }, 1);
  EXPECT_EQ(t.num_entities(), 2);
  EXPECT_EQ(t.num_tables(), 1);
  EXPECT_EQ(t.table_actors(0), 2);
  EXPECT_EQ(&t.q(0), &t.q(1));
  t.run_episode();
  EXPECT_NEAR(dense(t, 0)(0, 0), 0.75, 1e-6);
  EXPECT_NEAR(dense(t, 0)(1, 0), 1.5, 1e-6);
  // Under 1/n the shared counts count both actors' updates: 1/1 then 1/2.
  c.alpha = Schedule::visit_count(0.0);
  Trainer n(
      c, [] { return std::make_unique<testing::TwoStateChain>(1); }, 1);
  n.run_episode();
  EXPECT_EQ(n.q_visits(1).count(0), 2u);
  EXPECT_NEAR(dense(n, 0)(0, 0), 1.0, 1e-6);  // 1 then 1 + 1/2 (1 - 1)
  // beta < 1 keeps one table per entity.
  c.beta = 0.5;
  Trainer apart(
      c, [] { return std::make_unique<testing::TwoStateChain>(1); }, 1);
  EXPECT_EQ(apart.num_tables(), 2);
  EXPECT_NE(&apart.q(0), &apart.q(1));
}

TEST(Trainer, GroupMeansAverageTheEntities) {
  LearnerConfig opt = book_config(Algorithm::OptimizedSarsa);
  opt.entities = 3;
  Trainer t(opt, windy(), 2);
  const EpisodeRecord r = t.run_episode();
  EXPECT_TRUE(r.success);
  EXPECT_DOUBLE_EQ(r.success_rate, 1.0);
  EXPECT_GE(r.mean_steps * 3, double(r.steps));
  EXPECT_DOUBLE_EQ(r.mean_return, -r.mean_steps);  // windy: -1 per step
  EXPECT_DOUBLE_EQ(double(t.total_steps()), r.mean_steps * 3);
  EXPECT_EQ(r.env_steps, t.total_steps());  // three copies: every decision is a step
}

TEST(Trainer, RestoredStateContinuesIdentically) {
  LearnerConfig c = book_config(Algorithm::OptimizedSarsa);
  c.epsilon = Schedule::decaying(ScheduleOf::Epsilon, 0.3, 0.05, 40, ScheduleDecay::Exponential);
  Trainer a(c, windy(), 21);
  run(a, 15);
  const TrainerState saved = a.state();
  std::vector<AnyQTable> tables;
  for (int i = 0; i < a.num_entities(); ++i) tables.push_back(a.q(i));
  const auto continued = run(a, 15);

  Trainer b(c, windy(), 21);
  b.set_state(saved);
  for (int i = 0; i < b.num_entities(); ++i) b.q(i) = tables[i];
  EXPECT_EQ(b.episode(), 15u);
  EXPECT_EQ(figures(run(b, 15)), figures(continued));
  for (int i = 0; i < a.num_entities(); ++i) EXPECT_TRUE(same_values(dense(a, i), dense(b, i)));

  TrainerState wrong = saved;
  wrong.rngs.pop_back();
  EXPECT_THROW(b.set_state(wrong), std::invalid_argument);
}

TEST(Trainer, Td0LearnsTheValueOfTheBehaviourPolicy) {
  LearnerConfig c;
  c.algo = Algorithm::Td0;
  c.alpha = Schedule::alpha(0.5);
  c.gamma = 0.9;
  c.epsilon = Schedule::epsilon(1.0);  // uniform random behaviour
  Trainer t(
      c, [] { return std::make_unique<testing::TwoStateChain>(1); }, 1);
  ASSERT_TRUE(t.has_v());
  // Episode 1: V1 = 0.5 * 2 = 1 after V0 = 0.5 * (1 + 0.9 * 0) = 0.5.
  t.run_episode();
  EXPECT_NEAR(t.v(0)(0), 0.5, 1e-6);
  EXPECT_NEAR(t.v(0)(1), 1.0, 1e-6);
  t.train(60);
  EXPECT_NEAR(t.v(0)(1), 2.0, 1e-5);
  EXPECT_NEAR(t.v(0)(0), 1.0 + 0.9 * 2.0, 1e-5);
  // Two actions, uniform behaviour: rewards average 1.5 and 2.5, so V1 -> 2.5, V0 -> 1.5 + 0.9*2.5.
  c.alpha = Schedule::visit_count();  // 1/n averages exactly
  Trainer u(
      c, [] { return std::make_unique<testing::TwoStateChain>(2); }, 1);
  u.train(20000);
  EXPECT_NEAR(u.v(0)(1), 2.5, 0.02);
  EXPECT_NEAR(u.v(0)(0), 1.5 + 0.9 * 2.5, 0.03);
  Trainer s(book_config(Algorithm::Sarsa), windy(), 1);
  EXPECT_FALSE(s.has_v());
  EXPECT_THROW(s.v(0), std::logic_error);
}

TEST(Trainer, SarsaAndQLearningOnTheChainByHand) {
  LearnerConfig c;
  c.alpha = Schedule::alpha(0.5);
  c.gamma = 1.0;
  c.epsilon = Schedule::epsilon(0.0);
  for (Algorithm algo : {Algorithm::Sarsa, Algorithm::QLearning}) {
    c.algo = algo;
    Trainer t(
        c, [] { return std::make_unique<testing::TwoStateChain>(1); }, 1);
    t.train(2);
    // As in SarsaUpdate.TwoEpisodesOfTheChainByHand.
    EXPECT_NEAR(dense(t, 0)(0, 0), 1.25, 1e-6) << to_string(algo);
    EXPECT_NEAR(dense(t, 0)(1, 0), 1.5, 1e-6) << to_string(algo);
  }
}

TEST(Trainer, SparseTablesLearnTheSameAsDense) {
  LearnerConfig c = book_config(Algorithm::Sarsa);
  Trainer d(c, windy(), 4);
  c.table = TableKind::Sparse;
  Trainer s(c, windy(), 4);
  EXPECT_EQ(figures(run(d, 25)), figures(run(s, 25)));
  const auto& sq = std::get<SparseQTable>(s.q(0));
  for (std::uint32_t st = 0; st < 70; ++st)
    for (std::uint32_t a = 0; a < 4; ++a) EXPECT_FLOAT_EQ(sq.value(st, a), dense(d, 0)(st, a));
}

TEST(Trainer, MaxStepsPerEpisodeTruncates) {
  LearnerConfig c = book_config(Algorithm::QLearning);
  c.max_steps_per_episode = 5;
  Trainer t(c, windy(), 1);
  const EpisodeRecord r = t.run_episode();
  EXPECT_EQ(r.steps, 5u);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.success);
}

TEST(Trainer, RefusesBadConfigs) {
  auto refuses = [](const std::function<void(LearnerConfig&)>& edit, const std::string& what) {
    LearnerConfig c;
    edit(c);
    try {
      Trainer t(c, windy(), 1);
      ADD_FAILURE() << "accepted " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refuses([](LearnerConfig& c) { c.gamma = 1.5; }, "gamma must be in [0, 1] (got 1.5)");
  refuses([](LearnerConfig& c) { c.gamma = -0.1; }, "gamma");
  refuses([](LearnerConfig& c) { c.beta = -1; }, "beta must be >= 0 and finite (got -1)");
  refuses([](LearnerConfig& c) { c.entities = 0; }, "entities must be >= 1 (got 0)");
  refuses([](LearnerConfig& c) { c.max_table_bytes = 0; }, "max_table_bytes");
  EXPECT_THROW(Trainer(LearnerConfig{}, EnvironmentFactory{}, 1), std::invalid_argument);
}

TEST(Trainer, RefusesTablesOverTheMemoryLimit) {
  LearnerConfig c;
  c.max_table_bytes = 1000;  // windy needs 70 * 4 * 4 = 1120 bytes
  EXPECT_THROW(Trainer(c, windy(), 1), TableTooLarge);
  c.max_table_bytes = 1120;
  EXPECT_NO_THROW(Trainer(c, windy(), 1));
}

TEST(Trainer, AlgorithmNamesRoundTrip) {
  for (Algorithm a :
       {Algorithm::Sarsa, Algorithm::QLearning, Algorithm::OptimizedSarsa, Algorithm::Td0})
    EXPECT_EQ(algorithm_from_string(to_string(a)), a);
  EXPECT_THROW(algorithm_from_string("dqn"), std::invalid_argument);
  EXPECT_EQ(table_kind_from_string("sparse"), TableKind::Sparse);
}

TEST(GreedyRollout, FollowsTheTableToTheGoal) {
  Gridworld g(windy_gridworld_spec());
  QTable q(70, 4, -1.0f);
  // A hand-made policy: right along row 3 (the wind will carry it up; it just reports states).
  for (std::uint32_t s = 0; s < 70; ++s) q(s, kRight) = 0.0f;
  Rng rng(1);
  const Rollout r = greedy_rollout(g, q, 50, rng);
  ASSERT_GE(r.states.size(), 2u);
  EXPECT_EQ(r.states.front(), g.state_of({3, 0}));
  EXPECT_EQ(r.states.size(), r.steps() + 1);
  EXPECT_EQ(r.states[1], g.state_of({3, 1}));
  EXPECT_LE(r.steps(), 50u);
}

TEST(GreedyRollout, StopsAtTheFirstReturnToAState) {
  GridworldSpec spec;
  spec.rows = 1;
  spec.cols = 4;
  spec.start = {0, 0};
  spec.goal = {0, 3};
  spec.wind.clear();
  Gridworld g(spec);
  QTable q(4, 4, -1.0f);
  q(g.state_of({0, 0}), kRight) = 0.0f;  // 0 -> 1
  q(g.state_of({0, 1}), kLeft) = 0.0f;   // 1 -> 0: a two-cycle
  Rng rng(1);
  const Rollout r = greedy_rollout(g, q, 50, rng);
  EXPECT_TRUE(r.loop);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.steps(), 2u);
  EXPECT_EQ(r.loop_start, 0u);
  EXPECT_EQ(r.loop_length(), 2u);
  Rng again(1);
  const Rollout capped = greedy_rollout(g, q, 50, again, false);
  EXPECT_FALSE(capped.loop);
  EXPECT_EQ(capped.steps(), 50u);
  // A path that reaches the goal is no loop.
  q(g.state_of({0, 1}), kRight) = 1.0f;
  q(g.state_of({0, 2}), kRight) = 1.0f;
  Rng third(1);
  const Rollout found = greedy_rollout(g, q, 50, third);
  EXPECT_TRUE(found.success);
  EXPECT_FALSE(found.loop);
  EXPECT_EQ(found.steps(), 3u);
}

}  // namespace
}  // namespace pitch::learning
