// Policies: greedy with seeded random tie-breaking, epsilon-greedy frequencies, hybrid greedy.
#include "learning/policy.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "learning/q_table.h"
#include "learning/sparse_q_table.h"

namespace pitch::learning {
namespace {

TEST(GreedyPolicy, PicksTheArgmaxWithoutDrawing) {
  QTable q(1, 5);
  q(0, 3) = 1.0f;
  GreedyPolicy policy(q);
  Rng rng(7), untouched(7);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(policy.action(0, rng), 3u);
  EXPECT_EQ(rng.next(), untouched.next());  // a unique maximum consumes no randomness
}

TEST(GreedyPolicy, BreaksTiesUniformlyAtRandomAndSeeded) {
  QTable q(1, 5);
  q(0, 0) = -1.0f;  // actions 1..4 tie at 0
  GreedyPolicy policy(q);
  Rng rng(42);
  std::array<int, 5> counts{};
  std::vector<std::uint32_t> first;
  for (int i = 0; i < 40000; ++i) {
    const std::uint32_t a = policy.action(0, rng);
    ++counts[a];
    if (i < 50) first.push_back(a);
  }
  EXPECT_EQ(counts[0], 0);
  for (int a = 1; a < 5; ++a) EXPECT_NEAR(counts[a] / 40000.0, 0.25, 0.02) << a;
  Rng again(42), other(43);
  std::vector<std::uint32_t> same, different;
  for (int i = 0; i < 50; ++i) same.push_back(policy.action(0, again));
  for (int i = 0; i < 50; ++i) different.push_back(policy.action(0, other));
  EXPECT_EQ(same, first);
  EXPECT_NE(different, first);
}

TEST(GreedyPolicy, WorksOnSparseTables) {
  SparseQTable q(100, 3);
  q.at(50, 2) = 1.0f;
  GreedyPolicy policy(q);
  Rng rng(1);
  EXPECT_EQ(policy.action(50, rng), 2u);
}

TEST(EpsilonGreedyPolicy, ExploresWithTheRightFrequency) {
  QTable q(1, 4);
  q(0, 2) = 1.0f;
  EpsilonGreedyPolicy policy(q, 0.2);
  Rng rng(3);
  std::array<int, 4> counts{};
  const int n = 100000;
  for (int i = 0; i < n; ++i) ++counts[policy.action(0, rng)];
  // greedy: 1 - eps + eps/4 = 0.85; each other action eps/4 = 0.05
  EXPECT_NEAR(counts[2] / double(n), 0.85, 0.01);
  for (int a : {0, 1, 3}) EXPECT_NEAR(counts[a] / double(n), 0.05, 0.005) << a;
}

TEST(EpsilonGreedyPolicy, ZeroIsGreedyAndOneIsUniform) {
  QTable q(1, 4);
  q(0, 1) = 1.0f;
  EpsilonGreedyPolicy greedy(q, 0.0), uniform(q, 1.0);
  Rng rng(5);
  std::array<int, 4> counts{};
  for (int i = 0; i < 40000; ++i) {
    EXPECT_EQ(greedy.action(0, rng), 1u);
    ++counts[uniform.action(0, rng)];
  }
  for (int a = 0; a < 4; ++a) EXPECT_NEAR(counts[a] / 40000.0, 0.25, 0.02) << a;
}

TEST(EpsilonGreedyPolicy, RefusesEpsilonOutOfRange) {
  QTable q(1, 4);
  EXPECT_THROW(EpsilonGreedyPolicy(q, 1.01), std::invalid_argument);
  EXPECT_THROW(EpsilonGreedyPolicy(q, -0.5), std::invalid_argument);
  EpsilonGreedyPolicy p(q, 0.5);
  EXPECT_THROW(p.set_epsilon(2.0), std::invalid_argument);
  EXPECT_DOUBLE_EQ(p.epsilon(), 0.5);
}

}  // namespace
}  // namespace pitch::learning
