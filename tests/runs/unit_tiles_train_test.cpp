// sarsa-lambda on the gridworlds and ball finding through train_world: the greedy path read
// from the run's q.qtable is the one the learner's own (double) values give, and summary.json
// reports it; the table file holds the weights exactly.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "agents/ball_finding.h"
#include "learning/gridworld.h"
#include "learning/seed_streams.h"
#include "learning/tabular_features.h"
#include "tests/runs/run_test_files.h"
#include "tools/check/table_policy.h"
#include "tools/runs/experiment.h"
#include "tools/runs/train_job.h"
#include "worlds/learner_config.h"
#include "worlds/world_loader.h"

namespace pitch::runs {
namespace {

using testing::fresh;
using testing::kWorlds;

/// The greedy path of the learner's own weights (doubles, LinearSarsaLambda::values), with
/// greedy_rollout's rules: ties from `rng`, stop at an end, after `max_steps` or at a revisit.
std::vector<std::uint32_t> learner_greedy_path(learning::Environment& env,
                                               const learning::LinearSarsaLambda& learner,
                                               std::size_t max_steps, learning::Rng& rng) {
  std::vector<std::uint32_t> states{env.reset(rng)};
  std::unordered_map<std::uint32_t, int> seen{{states[0], 0}};
  std::vector<double> q;
  for (std::size_t t = 0; t < max_steps; ++t) {
    const double x = states.back();
    learner.values(&x, q);
    const std::uint32_t a = learning::argmax_random_tie(q.data(), env.num_actions(), rng);
    const learning::Step st = env.step(a, rng);
    states.push_back(st.next_state);
    if (st.terminal || st.truncated || !seen.try_emplace(st.next_state, 0).second) break;
  }
  return states;
}

/// Trains `w` through train_world into a fresh directory and, separately, a trainer of the same
/// config and seed; checks the table file against the learner's weights and returns the greedy
/// paths from the file's table and from the learner, both started from `env` with the greedy
/// stream's Rng.
struct Paths {
  std::vector<std::uint32_t> from_file, from_learner;
  RunResult result;
};
Paths paths(const worlds::World& w, const std::string& name,
            const std::function<std::unique_ptr<learning::Environment>()>& env,
            std::size_t max_steps) {
  TrainJob job;
  job.out = fresh(name);
  Paths p;
  p.result = train_world(w, job);
  const auto experiment = make_experiment(w);
  const auto trainer = experiment->make_trainer(worlds::to_learner_config(w.learning), w.seed);
  EXPECT_TRUE(trainer->unit_tiles());
  trainer->train(static_cast<std::uint64_t>(w.training.episodes));
  const learning::LinearSarsaLambda& learner = trainer->linear_learner();
  const std::uint32_t states = trainer->num_states(), actions = trainer->num_actions();
  const learning::AnyQTable table = check::load_run_table(job.out / "q.qtable", states, actions);
  const auto& q = std::get<learning::QTable>(table);
  std::uint64_t differ = 0, moved = 0;
  for (std::uint32_t s = 0; s < states; ++s)
    for (std::uint32_t a = 0; a < actions; ++a) {
      const double x =
          learner.weights()[static_cast<Eigen::Index>(learning::unit_tile_index(states, s, a))];
      differ += static_cast<double>(q.value(s, a)) != x;
      moved += x != w.learning.initial_q;
    }
  EXPECT_EQ(differ, 0u);  // the file is the weights, value for value
  EXPECT_GT(moved, 50u);
  const std::uint64_t greedy = learning::derive_seed(w.seed, learning::kGreedyStream);
  learning::Rng r1(greedy), r2(greedy);
  const auto e1 = env(), e2 = env();
  p.from_file = learning::greedy_rollout(*e1, table, max_steps, r1).states;
  p.from_learner = learner_greedy_path(*e2, learner, max_steps, r2);
  return p;
}

TEST(UnitTilesTraining, WindyGreedyPathFromTheFilesIsTheLearnersOwn) {
  for (const char* lambda : {"0", "0.9"}) {
    SCOPED_TRACE(lambda);
    const worlds::World w =
        worlds::load_world(kWorlds + "gridworld/windy.yaml",
                           {"learning.algo=sarsa-lambda", std::string("learning.lambda=") + lambda,
                            "training.episodes=150", "seed=2"});
    const learning::GridworldSpec spec = w.gridworld;
    const Paths p = paths(
        w, std::string("unit_tiles/windy") + lambda,
        [spec] { return std::make_unique<learning::Gridworld>(spec); }, 7 * 10 * 4);
    EXPECT_EQ(p.from_file, p.from_learner);
    const auto& g = std::get<GridworldResult>(p.result.kind);
    ASSERT_EQ(g.greedy_path.size(), p.from_file.size());
    learning::Gridworld grid(spec);
    for (std::size_t i = 0; i < p.from_file.size(); ++i) {
      const learning::Cell c = grid.cell_of(p.from_file[i]);
      EXPECT_EQ(g.greedy_path[i][0], c.row);
      EXPECT_EQ(g.greedy_path[i][1], c.col);
    }
    EXPECT_TRUE(g.greedy_success);
  }
}

TEST(UnitTilesTraining, BallFindingGreedyPathFromTheFilesIsTheLearnersOwn) {
  const worlds::World w = worlds::load_world(
      kWorlds + "ball_finding_402.yaml",
      {"learning.algo=sarsa-lambda", "learning.lambda=0.9", "training.episodes=40"});
  const sim::WorldDef sim = w.sim;
  const agents::BallFindingDef def = w.ball_finding;
  const Paths p = paths(
      w, "unit_tiles/ball",
      [sim, def] { return std::make_unique<agents::BallFindingEnv>(sim, def, 0); }, 100);
  EXPECT_EQ(p.from_file, p.from_learner);
  const auto& b = std::get<BallFindingResult>(p.result.kind);
  EXPECT_TRUE(b.greedy_success);
  EXPECT_EQ(static_cast<std::size_t>(b.greedy_steps) + 1, p.from_file.size());
}

}  // namespace
}  // namespace pitch::runs
