// Determinism of the files a training writes, in process through the request layer `pitch
// train` uses (runs::plan_train, run_train; tools/runs/request.h): the same world and seed give
// byte-identical metrics.csv and tables for every tabular algorithm on the cliff gridworld and
// for ball finding on the physics, and another seed gives other files.
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "tests/runs/run_test_files.h"
#include "tools/runs/request.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;
using testing::fresh;
using testing::kWorlds;
using testing::slurp;

/// `pitch train WORLD --episodes N --seed S [--algo A] --quiet --out OUT`; the run's directory.
fs::path train(const std::string& world, std::int64_t episodes, std::int64_t seed,
               std::optional<std::string> algo, const std::string& name) {
  TrainRequest r;
  r.world.world = kWorlds + world;
  r.world.episodes = episodes;
  r.world.seed = seed;
  r.world.algo = std::move(algo);
  r.out = fresh("determinism/" + name);
  EXPECT_NO_THROW(run_train(plan_train(r))) << name;
  return r.out;
}

TEST(TrainDeterminism, EveryTabularAlgorithmIsDeterministicPerSeed) {
  auto files = [](const char* algo, int seed, const std::string& name) {
    const fs::path run = train("gridworld/cliff.yaml", 60, seed, algo, std::string(algo) + name);
    return slurp(run / "metrics.csv") + slurp(run / "q.qtable");
  };
  for (const char* algo : {"sarsa", "q-learning", "optimized-sarsa", "td0"}) {
    SCOPED_TRACE(algo);
    const std::string a = files(algo, 11, "a");
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, files(algo, 11, "b"));
    EXPECT_NE(a, files(algo, 12, "c"));
  }
}

TEST(TrainDeterminism, BallFindingIsByteIdenticalPerSeedAndDiffersAcrossSeeds) {
  auto metrics = [](int seed, const std::string& name) {
    return slurp(train("ball_finding_402.yaml", 12, seed, std::nullopt, "bf_" + name) /
                 "metrics.csv");
  };
  const std::string a = metrics(4, "a");
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(
      a.substr(0, a.find('\n')),
      "episode,steps,return,success,epsilon,env_steps,optimal_steps,physics_steps,physics_time,"
      "epoch_success_share,ball_area_changes,faults,greedy_steps");
  EXPECT_EQ(a, metrics(4, "b"));
  EXPECT_NE(a, metrics(5, "c"));
}

}  // namespace
}  // namespace pitch::runs
