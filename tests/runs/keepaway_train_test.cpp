// Keepaway through `pitch train`'s one path (train_world): the run files, the cumulative
// simulated hours, determinism, and a short training that keeps the ball longer than the random
// policy on the same evaluation kick-offs.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "agents/keepaway.h"
#include "learning/weights_file.h"
#include "tests/cli/metrics_csv.h"
#include "tests/runs/run_test_files.h"
#include "tools/runs/errors.h"
#include "tools/runs/keepaway_weights.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_reader.h"
#include "tools/runs/train_job.h"
#include "worlds/world_loader.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;
using testing::fresh;
using testing::kWorlds;
using testing::slurp;

worlds::World keepaway(int episodes, std::vector<std::string> extra = {},
                       const std::string& file = "keepaway_3v2.yaml") {
  extra.push_back("training.episodes=" + std::to_string(episodes));
  extra.push_back("experiment.eval_episodes=20");
  return worlds::load_world(kWorlds + file, extra);
}

/// The values of metrics.csv column `name`.
std::vector<double> column(const fs::path& dir, const std::string& name) {
  return pitch::testing::csv_column(slurp(dir / "metrics.csv"), name);
}

TEST(KeepawayTraining, WritesTheRunFilesWithEpisodeSecondsAndSimulatedHours) {
  TrainJob job;
  job.out = fresh("keepaway/files");
  const worlds::World w = keepaway(30);
  const RunResult r = train_world(w, job);
  const auto& k = std::get<KeepawayResult>(r.kind);
  EXPECT_EQ(k.keepers, 3u);
  EXPECT_EQ(k.eval_episodes, 20u);
  const std::vector<double> seconds = column(job.out, "episode_duration");
  const std::vector<double> hours = column(job.out, "simulated_hours");
  ASSERT_EQ(seconds.size(), 30u);
  double sum = 0;
  for (std::size_t i = 0; i < seconds.size(); ++i) {
    EXPECT_GT(seconds[i], 1.0);
    sum += seconds[i];
    EXPECT_NEAR(hours[i], sum / 3600, 1e-9);
  }
  EXPECT_NEAR(k.simulated_hours, sum / 3600, 1e-9);
  // The return of an episode is its duration less the first tick (rewards: seconds per decision).
  const std::vector<double> returns = column(job.out, "return");
  for (std::size_t i = 0; i < seconds.size(); ++i)
    EXPECT_NEAR(returns[i] + w.sim.physics.dt, seconds[i], 1e-6);
  // summary.json reads back into the same typed result, weights.lweights into the learner.
  const RunFiles files = read_run(job.out);
  EXPECT_EQ(std::get<KeepawayResult>(files.result.kind), k);
  learning::LinearSarsaLambda learner(agents::keepaway_tile_coding(w.keepaway), {});
  EXPECT_EQ(learning::load_weights(job.out / "weights.lweights", learner), w.content_hash);
  EXPECT_GT(learner.weights().cwiseAbs().sum(), 0.0);
  // The ratios to the benchmarks, from the same kick-offs (their hash is in summary.json).
  const nlohmann::json summary = nlohmann::json::parse(slurp(job.out / "summary.json"));
  EXPECT_NE(k.kickoffs, 0u);
  EXPECT_EQ(summary.at("eval_kickoffs"), hex64(k.kickoffs));
  EXPECT_DOUBLE_EQ(summary.at("ratio_learned_hand_coded").get<double>(),
                   k.learned.mean_duration / k.hand_coded.mean_duration);
  EXPECT_DOUBLE_EQ(summary.at("ratio_learned_random").get<double>(),
                   k.learned.mean_duration / k.random.mean_duration);
  EXPECT_DOUBLE_EQ(summary.at("ratio_learned_hold").get<double>(),
                   k.learned.mean_duration / k.hold.mean_duration);
}

TEST(KeepawayTraining, TheWeightsLoaderChecksTheWorldTheWeightsWereLearnedIn) {
  TrainJob job;
  job.out = fresh("keepaway/weights");
  const worlds::World w = keepaway(5);
  train_world(w, job);
  const RunFiles files = read_run(job.out);
  learning::LinearSarsaLambda direct(agents::keepaway_tile_coding(w.keepaway), {});
  learning::load_weights(job.out / "weights.lweights", direct);
  EXPECT_EQ(load_keepaway_weights(files).weights(), direct.weights());
  // The same weights stamped with another world's hash: refused, naming the file.
  learning::save_weights(job.out / "weights.lweights", direct, w.content_hash + 1);
  try {
    (void)load_keepaway_weights(files);
    FAIL() << "weights of another world accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("weights.lweights: the weights were trained on another "
                                         "world"),
              std::string::npos)
        << e.what();
  }
  fs::remove(job.out / "weights.lweights");
  EXPECT_THROW((void)load_keepaway_weights(files), InputError);
}

TEST(KeepawayTraining, TheShippedWorldsDribblerPassTrainsEndToEnd) {
  TrainJob job;
  job.out = fresh("keepaway/dribbler");
  const worlds::World w = keepaway(20);
  ASSERT_EQ(w.keepaway.pass, agents::KeepawayPassStyle::kDribbler);
  // The walk-round pass is the named variant.
  EXPECT_EQ(keepaway(1, {}, "keepaway_3v2_walkround.yaml").keepaway.pass,
            agents::KeepawayPassStyle::kWalkRound);
  const RunResult r = train_world(w, job);
  const auto& k = std::get<KeepawayResult>(r.kind);
  double passes = 0;
  for (double p : column(job.out, "passes")) passes += p;
  EXPECT_GT(passes, 0.0);
  // Its benchmarks play the dribbler pass: the passing ones outlast always-hold.
  EXPECT_GT(k.hand_coded.mean_duration, k.hold.mean_duration);
  EXPECT_GT(k.random.mean_duration, k.hold.mean_duration);
  EXPECT_GT(k.hand_coded.mean_passes, 1.0);
}

TEST(KeepawayTraining, SameSeedIsBitIdenticalAndOtherSeedsDiffer) {
  const auto run = [](const std::string& name, std::vector<std::string> sets) {
    TrainJob job;
    job.out = fresh("keepaway/" + name);
    train_world(keepaway(15, std::move(sets)), job);
    return slurp(job.out / "metrics.csv") + slurp(job.out / "weights.lweights");
  };
  const std::string a = run("a", {}), b = run("b", {}), c = run("c", {"seed=2"});
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(KeepawayTraining, AShortTrainingKeepsTheBallLongerThanRandomOnTheSameKickOffs) {
  TrainJob job;
  job.out = fresh("keepaway/short");
  // The earlier setting (fast keepers, optimistic values): 300 episodes are enough there.
  const RunResult r = train_world(keepaway(300, {}, "keepaway_3v2_fast.yaml"), job);
  const auto& k = std::get<KeepawayResult>(r.kind);
  // Measured: 5.0 s learned, 3.7 s random, 2.5 s always hold (4.7 s hand-coded) over these 20
  // kick-offs.
  EXPECT_GT(k.learned.mean_duration, k.random.mean_duration + 0.3);
  EXPECT_GT(k.learned.mean_duration, k.hold.mean_duration);
}

}  // namespace
}  // namespace pitch::runs
