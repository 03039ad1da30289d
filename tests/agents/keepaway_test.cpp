// Keepaway on the physics: the state variables on hand-placed positions, a pass reaching a
// teammate, a taker touching the ball ending the episode, the benchmark policies, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "agents/keepaway.h"
#include "learning/rng.h"
#include "learning/trainer.h"

namespace pitch::agents {
namespace {

sim::WorldDef world(const KeepawayDef& d = {}) {
  sim::WorldDef w;
  w.ball.restitution = 0.1;
  keepaway_kickoff(w, d);
  return w;
}

TEST(KeepawayState, ThirteenVariablesOnHandPlacedPositions) {
  EXPECT_EQ(keepaway_state_size(3, 2), 13);
  EXPECT_EQ(keepaway_state_size(4, 3), 19);
  // K1 at the centre, K2 0.6 m east, K3 0.8 m north; takers A (0.3, 0.1), B (-0.4, 0).
  const std::vector<sim::Vec2> keepers = {{0.0, 0.8}, {0.0, 0.0}, {0.6, 0.0}};
  const std::vector<sim::Vec2> takers = {{-0.4, 0.0}, {0.3, 0.1}};
  std::vector<double> s(13);
  std::vector<int> mates;
  keepaway_state({0.0, 0.0}, keepers, takers, 1, s, &mates);
  const double a = std::sqrt(0.1);            // |K1 A| = |A C| = |K2 A|
  const double k3a = std::sqrt(0.09 + 0.49);  // |K3 A|
  const double ang_a = std::atan2(0.1, 0.3);  // lane K1-K2 (east) against A
  const double expected[13] = {0.0,   0.6,
                               0.8,         // dist(Ki, C): K1, K2, K3
                               a,     0.4,  // dist(Tj, C): T1 = A, T2 = B
                               0.6,   0.8,  // dist(K1, K2), dist(K1, K3)
                               a,     0.4,  // dist(K1, T1), dist(K1, T2)
                               a,     k3a,  // min dist(K2, T), min dist(K3, T)
                               ang_a, std::numbers::pi / 2 - ang_a};  // min lane angles
  for (int i = 0; i < 13; ++i) EXPECT_NEAR(s[i], expected[i], 1e-12) << "variable " << i;
  EXPECT_EQ(mates, (std::vector<int>{2, 0}));  // K2 = keeper 2 (0.6 m), K3 = keeper 0
}

TEST(Keepaway, APassReachesAStillTeammate) {
  KeepawayDef d;
  d.taker_speed = 1e-6;  // takers stand still in their corner
  d.start_jitter = 0.0;
  KeepawayEnv env(world(d), d);
  learning::Rng rng(1);
  std::vector<double> s(13);
  env.reset(rng, s);
  ASSERT_EQ(env.holder(), 0);
  for (int k = 1; k <= 2; ++k) {
    env.reset(rng, s);
    const int to = env.teammate(k);
    const sim::Vec2 start =
        env.match().state().robots[static_cast<std::size_t>(to)].pose.position();
    const learning::FeatureStep st = env.step(static_cast<std::uint32_t>(k), rng, s);
    ASSERT_FALSE(st.terminal || st.truncated)
        << "pass " << k << " end " << static_cast<int>(env.episode().end) << " after "
        << st.duration;
    EXPECT_EQ(env.holder(), to) << "pass " << k;
    EXPECT_EQ(env.episode().passes, 1);
    EXPECT_GT(st.duration, 0.3);
    EXPECT_NEAR(st.reward, st.duration, 1e-12);
    // The receiver stayed put (it only stepped onto the ball's path).
    const sim::Vec2 end = env.match().state().robots[static_cast<std::size_t>(to)].pose.position();
    EXPECT_LT((end - start).norm(), 0.2) << "pass " << k;
  }
}

TEST(Keepaway, ATakerTouchingTheBallEndsTheEpisode) {
  KeepawayDef d;
  KeepawayEnv env(world(d), d);
  learning::Rng rng(2);
  std::vector<double> s(13);
  env.reset(rng, s);
  learning::FeatureStep st;
  double total = 0.0;
  int decisions = 0;
  do {
    st = env.step(0, rng, s);  // always hold: the takers walk up to the ball
    total += st.reward;
    ++decisions;
  } while (!st.terminal && !st.truncated && decisions < 10000);
  EXPECT_TRUE(st.terminal);
  EXPECT_EQ(env.episode().end, KeepawayEnd::kTaker);
  ASSERT_GE(env.episode().ending_taker, 0);
  // The taker is at the ball: its body within the gap (plus one step's travel) of the ball.
  const sim::MatchState& m = env.match().state();
  const sim::Vec2 t =
      m.robots[static_cast<std::size_t>(3 + env.episode().ending_taker)].pose.position();
  EXPECT_LT((t - m.ball.position).norm(), 0.075 * std::sqrt(0.5) + 0.0213 + 0.01);
  // Rewards add up to the episode's duration (from the first decision at the first tick).
  EXPECT_NEAR(total + 1.0 / 60, env.episode().duration, 1e-9);
  EXPECT_EQ(env.episode().holds, decisions);
}

TEST(Keepaway, BenchmarkPoliciesOnTheSameKickOffs) {
  KeepawayDef d;
  KeepawayEnv env(world(d), d);
  const auto random = evaluate_keepaway(env, KeepawayPolicy::kRandom, nullptr, 20, 5);
  const auto hold = evaluate_keepaway(env, KeepawayPolicy::kHold, nullptr, 20, 5);
  const auto hand = evaluate_keepaway(env, KeepawayPolicy::kHandCoded, nullptr, 20, 5);
  EXPECT_EQ(hold.mean_passes, 0.0);
  EXPECT_EQ(hold.taker_rate, 1.0);
  EXPECT_GT(random.mean_passes, 0.5);
  EXPECT_GT(hand.mean_passes, 0.5);
  // Holding lasts until the takers arrive (about 3 s from their corner); the hand-coded
  // policy passes away from them and keeps the ball longer.
  EXPECT_GT(hold.mean_duration, 2.0);
  EXPECT_GT(hand.mean_duration, hold.mean_duration);
  EXPECT_THROW(evaluate_keepaway(env, KeepawayPolicy::kLearned, nullptr, 1, 5),
               std::invalid_argument);
}

TEST(Keepaway, SameSeedIsBitIdenticalAndOtherSeedsDiffer) {
  const auto run = [](std::uint64_t seed) {
    KeepawayEnv env(world(), KeepawayDef{});
    learning::Rng rng(seed);
    std::vector<double> s(13), all;
    for (int e = 0; e < 3; ++e) {
      env.reset(rng, s);
      learning::FeatureStep st;
      do {
        st = env.step(env.benchmark_action(KeepawayPolicy::kRandom, rng), rng, s);
        all.push_back(st.duration);
      } while (!st.terminal && !st.truncated);
      all.push_back(env.match().state().ball.position.x);
    }
    return all;
  };
  EXPECT_EQ(run(4), run(4));
  EXPECT_NE(run(4), run(5));
}

TEST(Keepaway, NothingCarriesOverFromOneEpisodeToTheNext) {
  // An episode played after others equals the same episode of a fresh environment (the same
  // Rng state at reset): what a resumed run relies on. The keeper that took the ball at
  // kick-off used to keep the open target of its last episode.
  const auto episode = [](KeepawayEnv& env, learning::Rng& rng) {
    std::vector<double> s(13), out;
    env.reset(rng, s);
    learning::FeatureStep st;
    do {
      st = env.step(env.benchmark_action(KeepawayPolicy::kHandCoded, rng), rng, s);
      out.push_back(st.duration);
      out.insert(out.end(), s.begin(), s.end());
    } while (!st.terminal && !st.truncated);
    return out;
  };
  KeepawayEnv played(world(), KeepawayDef{});
  learning::Rng rng(11);
  for (int e = 0; e < 25; ++e) {
    const learning::Rng at_reset = rng;
    const std::vector<double> after_others = episode(played, rng);
    KeepawayEnv fresh(world(), KeepawayDef{});
    learning::Rng same = at_reset;
    ASSERT_EQ(episode(fresh, same), after_others) << "episode " << e;
  }
}

TEST(Keepaway, FourVersusThreeHasNineteenVariablesAndFourActions) {
  KeepawayDef d;
  d.keepers = 4;
  d.takers = 3;
  d.region = 2.0;
  KeepawayEnv env(world(d), d);
  EXPECT_EQ(env.num_variables(), 19);
  EXPECT_EQ(env.num_actions(), 4u);
  const auto hand = evaluate_keepaway(env, KeepawayPolicy::kHandCoded, nullptr, 5, 3);
  EXPECT_GT(hand.mean_duration, 1.0);
  d.takers = 2;
  EXPECT_THROW(KeepawayEnv(world(d), d), std::invalid_argument);
  KeepawayDef three;
  EXPECT_THROW(KeepawayEnv(world(three), d), std::invalid_argument);  // 3 + 2 robots for 4 v 3
}

// The study's setting on the physics: noise, random placement, one learner per keeper.
KeepawayDef study() {
  KeepawayDef d;
  d.keeper_speed = d.taker_speed = 0.6;
  d.start = KeepawayStart::kRandom;
  d.actuator_noise = 0.1;
  d.kick_noise = 0.05;
  d.per_keeper = true;
  d.clear_unchosen_traces = true;
  return d;
}

/// Every pose and the ball of every tick of `episodes` hand-coded episodes from Rng(seed), as
/// bytes (doubles).
std::vector<double> played(const KeepawayDef& d, std::uint64_t seed, int episodes = 3) {
  KeepawayEnv env(world(d), d, 1);
  learning::Rng rng(seed);
  std::vector<double> s(static_cast<std::size_t>(env.num_variables())), out;
  for (int e = 0; e < episodes; ++e) {
    env.reset(rng, s);
    learning::FeatureStep st;
    do st = env.step(env.benchmark_action(KeepawayPolicy::kHandCoded, rng), rng, s);
    while (!st.terminal && !st.truncated);
    for (const sim::Pose& p : env.robot_path()) out.insert(out.end(), {p.x, p.y, p.heading});
    for (const sim::Vec2& b : env.ball_path()) out.insert(out.end(), {b.x, b.y});
  }
  return out;
}

TEST(KeepawayStudy, NoiseIsSeededSameSeedSameBytesOtherSeedsDiffer) {
  const KeepawayDef d = study();
  EXPECT_EQ(played(d, 5), played(d, 5));
  EXPECT_NE(played(d, 5), played(d, 6));
  // The noise changes the play: the same kick-off draws without it give other paths.
  KeepawayDef still = d;
  still.actuator_noise = 0.0;
  EXPECT_NE(played(d, 5), played(still, 5));
  KeepawayDef straight = d;
  straight.kick_noise = 0.0;
  EXPECT_NE(played(d, 5), played(straight, 5));
}

TEST(KeepawayStudy, RandomPlacementSpreadsTheKeepersApartInsideTheRegion) {
  const KeepawayDef d = study();
  KeepawayEnv env(world(d), d);
  learning::Rng rng(3);
  std::vector<double> s(static_cast<std::size_t>(env.num_variables()));
  std::vector<sim::Vec2> first;
  double moved = 0.0;
  for (int e = 0; e < 40; ++e) {
    env.reset(rng, s);
    EXPECT_EQ(s.back(), 0.0);  // keeper 0 has the ball at kick-off
    std::vector<sim::Vec2> k;
    for (int i = 0; i < 3; ++i) k.push_back(env.match().state().robots[i].pose.position());
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(k[i].x), d.region / 2 - 0.19);
      EXPECT_LE(std::abs(k[i].y), d.region / 2 - 0.19);
      for (int j = 0; j < i; ++j) EXPECT_GE((k[i] - k[j]).norm(), 0.34);
    }
    for (int i = 0; i < 3; ++i)  // within region / 4 of its kick-off point
      EXPECT_LE((k[i] - env.match().robot_def(i).start.position()).norm(), d.region / 4 + 1e-9);
    if (e == 0) first = k;
    moved += (k[1] - first[1]).norm();
  }
  EXPECT_GT(moved / 39, 0.12);  // far more than the corners' +-5 cm jitter
}

TEST(KeepawayStudy, PerKeeperTilesBelongToOneKeeper) {
  const KeepawayDef d = study();
  const learning::TileCoder coder(keepaway_tile_coding(d));
  EXPECT_EQ(coder.spec().num_variables, 14);
  EXPECT_EQ(coder.tiles_per_point(), 13 * 32);
  std::vector<double> x(14, 0.5);
  std::vector<std::uint32_t> t0, t1, again;
  x[13] = 0;
  coder.tiles(x.data(), 1, t0);
  x[13] = 1;
  coder.tiles(x.data(), 1, t1);
  // The same state seen by keepers 0 and 1: (almost) no tile in common (hash collisions only).
  int shared = 0;
  for (std::uint32_t i : t0) shared += std::count(t1.begin(), t1.end(), i) > 0;
  EXPECT_LT(shared, 8);
  // A shared learner's coding ignores who decides.
  KeepawayDef one = d;
  one.per_keeper = false;
  EXPECT_EQ(learning::TileCoder(keepaway_tile_coding(one)).spec().num_variables, 13);
}

TEST(KeepawayStudy, PerKeeperLearnersEndWithDistinctWeights) {
  // 40 training episodes through the one Trainer: the same state has other values for each
  // keeper (each learnt its own), and the values of a shared learner do not depend on it.
  const auto values = [](bool per_keeper) {
    KeepawayDef d = study();
    d.per_keeper = per_keeper;
    learning::LearnerConfig c;
    c.algo = learning::Algorithm::SarsaLambda;
    c.alpha = learning::Schedule::alpha(0.125);
    c.epsilon = learning::Schedule::epsilon(0.01);
    c.initial_q = 0.0f;
    c.lambda = 0.0;
    const sim::WorldDef w = world(d);
    learning::Trainer t(
        c, [w, d] { return std::make_unique<KeepawayEnv>(w, d); }, keepaway_tile_coding(d), 7);
    t.linear_learner().set_clear_unchosen_traces(true);
    t.train(40);
    auto& env = static_cast<KeepawayEnv&>(t.feature_environment());
    learning::Rng rng(9);
    std::vector<double> s(static_cast<std::size_t>(env.num_variables()));
    env.reset(rng, s);
    std::vector<std::vector<double>> q(3);
    for (int k = 0; k < 3; ++k) {
      if (per_keeper) s.back() = k;
      t.linear_learner().values(s.data(), q[static_cast<std::size_t>(k)]);
    }
    return q;
  };
  const auto own = values(true);
  EXPECT_NE(own[0], own[1]);
  EXPECT_NE(own[0], own[2]);
  EXPECT_NE(own[1], own[2]);
  for (const auto& q : own) EXPECT_GT(*std::max_element(q.begin(), q.end()), 0.0);
  const auto shared = values(false);
  EXPECT_EQ(shared[0], shared[1]);
  EXPECT_GT(*std::max_element(shared[0].begin(), shared[0].end()), 0.0);
}

TEST(KeepawayStudy, EveryPolicyIsEvaluatedOnTheSameKickOffs) {
  const KeepawayDef d = study();
  KeepawayEnv env(world(d), d);
  learning::LinearSarsaLambda learner(keepaway_tile_coding(d), {});
  const auto learned = evaluate_keepaway(env, KeepawayPolicy::kLearned, &learner, 6, 21);
  const auto random = evaluate_keepaway(env, KeepawayPolicy::kRandom, nullptr, 6, 21);
  const auto hold = evaluate_keepaway(env, KeepawayPolicy::kHold, nullptr, 6, 21);
  const auto hand = evaluate_keepaway(env, KeepawayPolicy::kHandCoded, nullptr, 6, 21);
  EXPECT_NE(learned.kickoffs, 0u);
  EXPECT_EQ(random.kickoffs, learned.kickoffs);
  EXPECT_EQ(hold.kickoffs, learned.kickoffs);
  EXPECT_EQ(hand.kickoffs, learned.kickoffs);
  EXPECT_NE(hold.mean_duration, hand.mean_duration);  // the policies played them differently
  EXPECT_NE(evaluate_keepaway(env, KeepawayPolicy::kHold, nullptr, 6, 22).kickoffs,
            learned.kickoffs);
}

// The dribbler pass (experiment.pass: dribbler): trap, turn with the ball, kick.
TEST(KeepawayDribbler, APassReachesAStillTeammateOnItsDribblerAndASideOneSooner) {
  const auto pass_time = [](KeepawayPassStyle style, int k, bool* on_dribbler) {
    KeepawayDef d;
    d.taker_speed = 1e-6;  // takers stand still in their corner
    d.start_jitter = 0.0;
    d.pass = style;
    KeepawayEnv env(world(d), d);
    learning::Rng rng(1);
    std::vector<double> s(13);
    env.reset(rng, s);
    const int to = env.teammate(k);
    const learning::FeatureStep st = env.step(static_cast<std::uint32_t>(k), rng, s);
    EXPECT_FALSE(st.terminal || st.truncated) << "end " << static_cast<int>(env.episode().end);
    EXPECT_EQ(env.holder(), to);
    EXPECT_EQ(env.episode().passes, 1);
    *on_dribbler = env.match().state().robots[static_cast<std::size_t>(to)].holding;
    return st.duration;
  };
  for (int k = 1; k <= 2; ++k) {
    bool held = false, walk_held = true;
    const double dribbler = pass_time(KeepawayPassStyle::kDribbler, k, &held);
    const double walk = pass_time(KeepawayPassStyle::kWalkRound, k, &walk_held);
    EXPECT_TRUE(held) << "pass " << k << ": the receiver traps the ball on its dribbler";
    EXPECT_FALSE(walk_held) << "pass " << k << ": no dribbler in a walk-round world";
    EXPECT_GT(dribbler, 0.3) << "pass " << k;
    EXPECT_GT(walk, 0.3) << "pass " << k;
    // Pass 1 goes to the side (45 degrees off keeper 0's heading): the walk-round pass walks
    // round the ball first (2.3 s), the dribbler pass turns with it (1.9 s). Pass 2 is straight
    // ahead, 1.7 m: the soft dribbler pass (0.35 m/s on arrival) rolls longer there.
    if (k == 1) {
      EXPECT_LT(dribbler, walk - 0.2);
    }
  }
}

TEST(KeepawayDribbler, TheDribblerPassIsSeededAndPlaysOtherwiseThanTheWalkRoundPass) {
  KeepawayDef d = study();
  d.pass = KeepawayPassStyle::kDribbler;
  EXPECT_EQ(played(d, 5), played(d, 5));
  EXPECT_NE(played(d, 5), played(d, 6));
  EXPECT_NE(played(d, 5), played(study(), 5));
}

}  // namespace
}  // namespace pitch::agents
