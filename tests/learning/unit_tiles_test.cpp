// sarsa-lambda on a tabular environment through the one Trainer (TabularFeatures, unit tiles):
// with lambda = 0 it reproduces the tabular SARSA actor episode for episode (cut episodes
// included) and its table value for value, its float Q table is its weights, lambda 0.9 learns the
// windy gridworld in fewer decisions, and the memory limit is the table's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "learning/gridworld.h"
#include "learning/tabular_features.h"
#include "learning/trainer.h"

namespace pitch::learning {
namespace {

LearnerConfig config(Algorithm algo, double lambda, double alpha = 0.5) {
  LearnerConfig c;
  c.algo = algo;
  c.alpha = Schedule::alpha(alpha);
  c.gamma = 1.0;
  c.lambda = lambda;
  c.epsilon = Schedule::epsilon(0.1);
  return c;
}

EnvironmentFactory windy() {
  return [] { return std::make_unique<Gridworld>(windy_gridworld_spec()); };
}

/// (steps, return, success, truncated) of every episode.
struct Episodes {
  std::vector<std::uint64_t> steps;
  std::vector<double> returns;
  std::vector<bool> success, truncated;
  bool operator==(const Episodes&) const = default;
};

Episodes train(Trainer& t, int episodes) {
  Episodes r;
  for (int e = 0; e < episodes; ++e) {
    const EpisodeRecord rec = t.run_episode();
    r.steps.push_back(rec.steps);
    r.returns.push_back(rec.ret);
    r.success.push_back(rec.success);
    r.truncated.push_back(rec.truncated);
  }
  return r;
}

TEST(UnitTiles, TheCodingIsOneDenseTilePerStateAndAction) {
  const TileCoder coder(unit_tile_coding(70, 4));
  EXPECT_TRUE(coder.dense());
  EXPECT_EQ(coder.tiles_per_point(), 1);
  EXPECT_EQ(coder.table_size(), 280u);
  std::vector<std::uint32_t> tiles;
  for (std::uint32_t s = 0; s < 70; ++s)
    for (int a = 0; a < 4; ++a) {
      const double x = s;
      coder.tiles(&x, a, tiles);
      EXPECT_EQ(tiles[0], unit_tile_index(70, s, static_cast<std::uint32_t>(a)));
    }
  EXPECT_THROW(unit_tile_coding(1u << 31, 4), std::invalid_argument);
  EXPECT_THROW(unit_tile_coding(1u << 31, 1), std::invalid_argument);  // a count over int
  EXPECT_EQ(unit_tile_bytes(70, 4), 280u * 20u);
}

TEST(UnitTiles, LambdaZeroReproducesTabularSarsaEpisodeForEpisode) {
  Trainer sarsa(config(Algorithm::Sarsa, 0.0), windy(), 7);
  Trainer linear(config(Algorithm::SarsaLambda, 0.0), windy(), 7);
  ASSERT_TRUE(linear.linear());
  ASSERT_TRUE(linear.unit_tiles());
  EXPECT_FALSE(sarsa.unit_tiles());
  EXPECT_EQ(linear.num_tables(), 1);
  EXPECT_EQ(linear.num_states(), 70u);
  const Episodes a = train(sarsa, 200), b = train(linear, 200);
  EXPECT_TRUE(a == b);
  EXPECT_EQ(sarsa.total_steps(), linear.total_steps());
  // The weights hold float values (float_weights) and the table is them: equal to the SARSA
  // actor's table value for value.
  const QTable& qs = std::get<QTable>(sarsa.q(0));
  const QTable& ql = std::get<QTable>(linear.q(0));
  const Eigen::VectorXd& w = linear.linear_learner().weights();
  int moved = 0;
  for (std::uint32_t s = 0; s < 70; ++s)
    for (std::uint32_t a = 0; a < 4; ++a) {
      const double x = w[static_cast<Eigen::Index>(unit_tile_index(70, s, a))];
      EXPECT_EQ(static_cast<double>(ql.value(s, a)), x);
      EXPECT_EQ(qs.value(s, a), ql.value(s, a)) << "state " << s << " action " << a;
      moved += x != 0.0;
    }
  EXPECT_GT(moved, 150);
}

TEST(UnitTiles, CutEpisodesAreLearnedFromAsTheTabularActorsDo) {
  // 30 decisions at most: most early episodes are cut; the next action is still drawn and
  // bootstrapped from, so the Rng and the values stay those of SARSA.
  LearnerConfig c = config(Algorithm::Sarsa, 0.0);
  c.max_steps_per_episode = 30;
  LearnerConfig l = c;
  l.algo = Algorithm::SarsaLambda;
  Trainer sarsa(c, windy(), 3), linear(l, windy(), 3);
  const Episodes a = train(sarsa, 100), b = train(linear, 100);
  EXPECT_GT(std::count(a.truncated.begin(), a.truncated.end(), true), 10);
  EXPECT_TRUE(a == b);
}

TEST(UnitTiles, LambdaPointNineNeedsFewerDecisionsOnTheWindyGridworld) {
  // Decisions over the first 50 episodes, five seeds (measured: SARSA 4613-5140, lambda 0.9
  // 2586-3342 with the shipped windy world's settings).
  std::uint64_t sarsa_total = 0, lambda_total = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Trainer s(config(Algorithm::SarsaLambda, 0.0), windy(), seed);
    Trainer l(config(Algorithm::SarsaLambda, 0.9), windy(), seed);
    const Episodes a = train(s, 50), b = train(l, 50);
    const auto sum = [](const Episodes& r) {
      std::uint64_t n = 0;
      for (auto x : r.steps) n += x;
      return n;
    };
    EXPECT_LT(sum(b), sum(a)) << "seed " << seed;
    EXPECT_EQ(std::count(b.success.begin(), b.success.end(), true), 50);
    sarsa_total += sum(a);
    lambda_total += sum(b);
  }
  EXPECT_LT(static_cast<double>(lambda_total), 0.75 * static_cast<double>(sarsa_total));
}

TEST(UnitTiles, SameSeedIsBitIdenticalAndOtherSeedsDiffer) {
  const auto run = [](std::uint64_t seed) {
    Trainer t(config(Algorithm::SarsaLambda, 0.9), windy(), seed);
    const Episodes r = train(t, 30);
    return std::make_pair(r.steps, t.linear_learner().weights());
  };
  const auto a = run(4), b = run(4), c = run(5);
  EXPECT_EQ(a.first, b.first);
  EXPECT_TRUE(a.second == b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(UnitTiles, TheMemoryLimitCountsWeightsTracesAndTheFloatTable) {
  LearnerConfig c = config(Algorithm::SarsaLambda, 0.5);
  c.max_table_bytes = 280 * 20;  // exactly enough
  EXPECT_NO_THROW(Trainer(c, windy(), 1));
  c.max_table_bytes = 280 * 20 - 1;
  EXPECT_THROW(Trainer(c, windy(), 1), TableTooLarge);
  LearnerConfig visits = config(Algorithm::SarsaLambda, 0.5);
  visits.alpha = Schedule::visit_count();
  EXPECT_THROW(Trainer(visits, windy(), 1), std::invalid_argument);
}

}  // namespace
}  // namespace pitch::learning
