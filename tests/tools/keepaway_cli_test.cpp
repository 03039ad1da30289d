// Keepaway through the real `pitch` binary: train, eval (the four policies on the same
// kick-offs) and render (the region, paths and passes of a replayed evaluation kick-off).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "render/png_io.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;

TEST(KeepawayCli, TrainEvalAndRenderAShortRun) {
  TempDir dir("keepaway_cli");
  const std::string world = std::string(PITCH_SOURCE_DIR) + "/worlds/keepaway_3v2.yaml";
  const fs::path run = dir.path() / "run";
  CommandResult r = run_pitch("train " + world + " --out " + run.string() +
                              " --quiet --set training.episodes=40 --set "
                              "experiment.eval_episodes=5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_pitch("eval " + run.string() + " --placements 6 --seed 3 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json eval = nlohmann::json::parse(slurp(run / "eval.json"));
  EXPECT_EQ(eval.at("eval_episodes"), 6);
  EXPECT_EQ(eval.at("hold").at("mean_passes"), 0.0);
  EXPECT_GT(eval.at("hand_coded").at("mean_duration").get<double>(),
            eval.at("hold").at("mean_duration").get<double>());
  r = run_pitch("render " + run.string() + " --episodes 1,2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const render::Image learned = render::read_png(run / "images" / "keepaway_learned_1.png");
  const render::Image other = render::read_png(run / "images" / "keepaway_learned_2.png");
  EXPECT_EQ(learned.width, 800);
  EXPECT_NE(learned.rgba, other.rgba);  // another kick-off, another episode
  // A kick-off past the evaluation episodes is refused, and a checkpoint is not offered.
  EXPECT_EQ(run_pitch("render " + run.string() + " --episodes 9 --quiet").exit_code, 2);
  EXPECT_EQ(run_pitch("train " + world + " --out " + (dir.path() / "ck").string() +
                      " --quiet --set training.checkpoint_every=5")
                .exit_code,
            2);
}

}  // namespace
}  // namespace pitch::testing
