// Keepaway on the physics: the state variables on hand-placed positions, a pass reaching a
// teammate, a taker touching the ball ending the episode, the benchmark policies, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "agents/keepaway.h"
#include "learning/rng.h"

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

}  // namespace
}  // namespace pitch::agents
