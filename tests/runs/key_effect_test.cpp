// The key walk's last step (tests/worlds/key_walk_test.cpp checks every key against the structs
// a run is built from): for a sample of keys of every experiment kind, a tiny in-process
// training run with the key set to another value writes other metrics or tables than the run
// without it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/runs/run_test_files.h"
#include "tools/runs/train_job.h"
#include "worlds/world_loader.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;
using testing::fresh;
using testing::kWorlds;
using testing::slurp;

/// metrics.csv and the table files of a run (what a key must change).
std::map<std::string, std::string> outputs_of(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name == "metrics.csv" || e.path().extension() == ".qtable") out[name] = slurp(e.path());
  }
  return out;
}

struct Sample {
  const char* label;
  const char* world;
  std::vector<std::string> base;  ///< a tiny run of the kind
  std::vector<std::string> keys;  ///< key=value, each run on its own against the base
};

std::map<std::string, std::string> train(const Sample& s, const std::string& name,
                                         const std::vector<std::string>& extra) {
  std::vector<std::string> o = s.base;
  o.insert(o.end(), extra.begin(), extra.end());
  TrainJob job;
  job.out = fresh("key_effect/" + std::string(s.label) + name);
  train_world(worlds::load_world(kWorlds + s.world, o), job);
  return outputs_of(job.out);
}

TEST(KeyEffect, ASampleOfKeysChangesATinyRunOfEveryKind) {
  const std::vector<Sample> samples = {
      {"gridworld",
       "gridworld/windy.yaml",
       {"training.episodes=5"},
       {"experiment.rewards.step=-2", "learning.gamma=0.5", "experiment.wind.3=0"}},
      {"ball_finding",
       "ball_finding_402.yaml",
       {"training.episodes=2", "experiment.max_decisions=40"},
       {"robot.max_wheel_speed=1.2", "experiment.rewards.progress=0", "learning.initial_q=0",
        "experiment.ball.position=[0.5, 0.5]"}},
      {"shoot",
       "shoot_vs_keeper.yaml",
       {"training.episodes=4", "experiment.eval_episodes=2"},
       {"experiment.rewards.step=-0.5", "experiment.placement.x=[0.4, 1.0]", "seed=3"}},
      {"confrontation",
       "confrontation_2v2_tabular.yaml",
       {"training.episodes=2", "experiment.eval_episodes=1", "experiment.max_decisions=40"},
       {"experiment.rewards.step=-0.5", "experiment.opponent.skill=0.9", "ball.position=[0.2, 0.1]",
        "experiment.chase=push", "experiment.rewards.possession=0.5", "experiment.guard=true"}},
  };
  for (const Sample& s : samples) {
    SCOPED_TRACE(s.label);
    const auto base = train(s, "_base", {});
    ASSERT_TRUE(base.count("metrics.csv")) << "no metrics.csv";
    EXPECT_EQ(base, train(s, "_again", {})) << "the base run is not deterministic";
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      SCOPED_TRACE(s.keys[i]);
      EXPECT_NE(base, train(s, "_key" + std::to_string(i), {s.keys[i]}))
          << "the run's metrics and tables are the same without the key";
    }
  }
}

}  // namespace
}  // namespace pitch::runs
