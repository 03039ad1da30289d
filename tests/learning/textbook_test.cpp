// Sutton & Barto reproductions: windy gridworld (example 6.5) and cliff walking (example 6.6).
#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "learning/gridworld.h"
#include "learning/trainer.h"

namespace pitch::learning {
namespace {

LearnerConfig book(Algorithm algo, Schedule alpha = Schedule::alpha(0.5)) {
  LearnerConfig c;
  c.algo = algo;
  c.alpha = alpha;
  c.gamma = 1.0;
  c.epsilon = Schedule::epsilon(0.1);
  return c;
}

EnvironmentFactory world(GridworldSpec spec) {
  return [spec] { return std::make_unique<Gridworld>(spec); };
}

/// Episodes completed within the first `budget` decisions.
int episodes_within(Trainer& t, std::uint64_t budget) {
  std::uint64_t steps = 0;
  int done = 0;
  for (;;) {
    steps += t.run_episode().steps;
    if (steps > budget) return done;
    ++done;
  }
}

// Band established over seeds 0..199 (SARSA, epsilon 0.1, alpha 0.5, reward -1, gamma 1):
// episodes finished within the first 8000 steps: min 132, 1st percentile 139, median 161,
// 99th percentile 180, max 180; mean 160.3, sd 9.5 (the book's figure 6.3 shows about 170).
TEST(WindyGridworld, EpisodesWithinTheFirst8000StepsLieInTheBookBand) {
  std::vector<int> counts;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Trainer t(book(Algorithm::Sarsa), world(windy_gridworld_spec()), seed);
    counts.push_back(episodes_within(t, 8000));
    EXPECT_GE(counts.back(), 125) << "seed " << seed;
    EXPECT_LE(counts.back(), 195) << "seed " << seed;
  }
  const double mean = std::accumulate(counts.begin(), counts.end(), 0.0) / counts.size();
  EXPECT_GT(mean, 152.0);  // mean of 20 seeds: sd about 2.1 around 160.3
  EXPECT_LT(mean, 169.0);
}

// With alpha held at 0.5 the Q values stay noisy: measured over 200 seeds, the greedy path after
// 500 episodes is the 15-step optimum for 57 seeds, 16-21 steps for 116 and loops for 27 (nearly
// tied values in the calm left columns). "Long training" here therefore lets alpha decay
// linearly from 0.5 to 0.05 over 1000 episodes (epsilon stays 0.1): then all 200 seeds give 15.
TEST(WindyGridworld, GreedyPathAfterLongTrainingIsThe15StepOptimum) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Trainer t(book(Algorithm::Sarsa,
                   Schedule::decaying(ScheduleOf::Alpha, 0.5, 0.05, 1000, ScheduleDecay::Linear)),
              world(windy_gridworld_spec()), seed);
    t.train(1500);
    Gridworld g(windy_gridworld_spec());
    Rng rng(seed);
    const Rollout r = greedy_rollout(g, t.q(0), 1000, rng);
    EXPECT_TRUE(r.success) << "seed " << seed;
    EXPECT_EQ(r.steps(), 15u) << "seed " << seed;
  }
}

/// Mean return of episodes [from, to) of a fresh trainer.
double mean_return(Trainer& t, std::uint64_t from, std::uint64_t to) {
  double sum = 0.0;
  for (std::uint64_t e = 0; e < to; ++e) {
    const double r = t.run_episode().ret;
    if (e >= from) sum += r;
  }
  return sum / static_cast<double>(to - from);
}

// Over seeds 0..199 (epsilon 0.1, alpha 0.5, 500 episodes), the mean return per episode over
// episodes 100-499: SARSA -27.5 (per seed -48.2 .. -22.0), Q-learning -49.6 (-59.3 .. -39.2),
// as in the book's figure 6.4 (about -25 and -50). Single seeds can overlap, means do not.
TEST(CliffWalking, SarsaEarnsMoreOnlineThanQLearning) {
  double sarsa_sum = 0.0, q_sum = 0.0;
  const int seeds = 10;
  int sarsa_ahead = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    Trainer sarsa(book(Algorithm::Sarsa), world(cliff_walking_spec()), seed);
    Trainer q(book(Algorithm::QLearning), world(cliff_walking_spec()), seed);
    const double rs = mean_return(sarsa, 100, 500), rq = mean_return(q, 100, 500);
    sarsa_ahead += rs > rq;
    sarsa_sum += rs;
    q_sum += rq;
  }
  EXPECT_GE(sarsa_ahead, 8);
  EXPECT_GT(sarsa_sum / seeds, -36.0);
  EXPECT_LT(q_sum / seeds, -40.0);
  EXPECT_GT(sarsa_sum / seeds, q_sum / seeds + 10.0);
}

// Greedy paths after 500 episodes with alpha decaying 0.5 -> 0.05 (constant 0.5 leaves SARSA's
// greedy path looping for 35 of 200 seeds, for the same reason as in the windy world): over 200
// seeds SARSA's is the safe top path (17 steps) for 198 seeds and 15 / 19 steps for one each,
// never beside the cliff; Q-learning's is the 13-step edge path for all 200.
TEST(CliffWalking, SarsaTakesTheSafePathAndQLearningTheEdge) {
  const Schedule alpha =
      Schedule::decaying(ScheduleOf::Alpha, 0.5, 0.05, 500, ScheduleDecay::Linear);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    for (Algorithm algo : {Algorithm::Sarsa, Algorithm::QLearning}) {
      Trainer t(book(algo, alpha), world(cliff_walking_spec()), seed);
      t.train(500);
      Gridworld g(cliff_walking_spec());
      Rng rng(seed);
      const Rollout r = greedy_rollout(g, t.q(0), 1000, rng);
      EXPECT_TRUE(r.success) << to_string(algo) << " seed " << seed;
      Metrics m;
      g.episode_metrics(m);
      EXPECT_EQ(m[0].second, 0.0) << "fell off the cliff";
      int beside_cliff = 0;
      for (std::uint32_t s : r.states) {
        const Cell c = g.cell_of(s);
        beside_cliff += c.row == 2 && c.col >= 1 && c.col <= 10;
      }
      if (algo == Algorithm::Sarsa) {
        EXPECT_GE(r.steps(), 15u) << "seed " << seed;
        EXPECT_EQ(beside_cliff, 0) << "seed " << seed;
      } else {
        EXPECT_EQ(r.steps(), 13u) << "seed " << seed;
        EXPECT_EQ(beside_cliff, 10) << "seed " << seed;
      }
    }
  }
}

}  // namespace
}  // namespace pitch::learning
