// Short SARSA trainings on BallFindingEnv through learning::Trainer: the greedy path from the
// fixed start reaches the optimum, and equals a stored golden path (regression test).
// Regenerate the golden files with PITCH_UPDATE_GOLDEN=1 after an intended behaviour change.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "agents/ball_finding.h"
#include "agents/ball_finding_eval.h"
#include "learning/trainer.h"

namespace pitch::agents {
namespace {

struct Training {
  int cols = 20;
  sim::Vec2 ball{1.0, 0.5};  ///< start is the default [-1.0, -0.5]
  std::uint64_t seed = 1;
  int episodes = 0;
  float initial_q = 0.0f;
  std::string golden;  ///< file name in tests/golden/ball_finding
};

learning::LearnerConfig sarsa(float initial_q) {
  learning::LearnerConfig c;
  c.algo = learning::Algorithm::Sarsa;
  c.alpha = learning::AlphaSchedule::constant(0.5);
  c.gamma = 0.99;
  c.epsilon = learning::EpsilonSchedule::decaying(0.1, 0.01, 50, learning::Decay::Exponential);
  c.initial_q = initial_q;
  return c;
}

std::string golden_path(const std::string& name) {
  return std::string(PITCH_SOURCE_DIR) + "/tests/golden/ball_finding/" + name;
}

std::vector<int> read_path(const std::string& file) {
  std::ifstream in(file);
  std::vector<int> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    for (int a; ls >> a;) out.push_back(a);
  }
  return out;
}

void write_path(const std::string& file, const std::string& header, const std::vector<int>& p) {
  std::ofstream out(file);
  out << "# " << header << "\n";
  for (std::size_t i = 0; i < p.size(); ++i) out << p[i] << (i + 1 < p.size() ? " " : "\n");
}

void check_training(const Training& t) {
  sim::WorldDef world;
  world.teams[0].robots.emplace_back();
  BallFindingDef def;
  def.grid = {t.cols, t.cols};
  def.ball_position = t.ball;
  learning::Trainer trainer(
      sarsa(t.initial_q), [&] { return std::make_unique<BallFindingEnv>(world, def, 0); }, t.seed);
  trainer.train(static_cast<std::uint64_t>(t.episodes));

  BallFindingEnv env(world, def, 0);
  learning::Rng rng(learning::derive_seed(t.seed, 1000));
  const GreedyEvaluation g = evaluate_greedy(env, trainer.q(0), rng, 1000);
  EXPECT_TRUE(g.success);
  EXPECT_EQ(g.steps, g.optimal_steps);
  EXPECT_EQ(g.area_path.size(), static_cast<std::size_t>(g.steps) + 1);

  const std::string file = golden_path(t.golden);
  if (std::getenv("PITCH_UPDATE_GOLDEN") != nullptr) {
    std::ostringstream header;
    header << "greedy agent-area path, " << t.cols << "x" << t.cols << " grid, SARSA seed "
           << t.seed << ", " << t.episodes << " episodes, optimum " << g.optimal_steps;
    write_path(file, header.str(), g.area_path);
  }
  const std::vector<int> golden = read_path(file);
  ASSERT_FALSE(golden.empty()) << "missing golden file " << file;
  EXPECT_EQ(g.area_path, golden);
  EXPECT_EQ(golden.size(), static_cast<std::size_t>(g.optimal_steps) + 1);
}

// Seed 1 first gives the optimal greedy path after 108 episodes (seeds 1-5: 86-130).
TEST(BallFindingTraining, Sarsa402ReachesTheOptimumAndMatchesTheGoldenPath) {
  check_training({.cols = 20, .seed = 1, .episodes = 150, .golden = "greedy_402.txt"});
}

// The 2 m experiment on 1602 needs hundreds of episodes (see docs); this short run puts the ball
// 5 moves from the start. Seed 5 first gives the optimal greedy path after 23 episodes.
TEST(BallFindingTraining, Sarsa1602ShortRunReachesTheOptimumAndMatchesTheGoldenPath) {
  check_training(
      {.cols = 40, .ball = {-0.7, -0.4}, .seed = 5, .episodes = 40, .golden = "greedy_1602.txt"});
}

}  // namespace
}  // namespace pitch::agents
