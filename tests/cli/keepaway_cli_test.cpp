// Keepaway through the real `pitch` binary: train, eval (the four policies on the same
// kick-offs) and render (the region, paths and passes of a replayed evaluation kick-off; the
// HTML replay of the same kick-offs).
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
  // The replay page plays the same kick-offs, each by the learned and the hand-coded keepers:
  // one row per recorded instant, a possession event per pass, a steal when a taker ended it.
  r = run_pitch("render " + run.string() + " --html --episodes 1,2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = slurp(run / "images" / "replay.html");
  const std::string open = "id=\"pitch-replay-data\">";
  const auto a = html.find(open);
  ASSERT_NE(a, std::string::npos);
  const nlohmann::json page = nlohmann::json::parse(
      html.substr(a + open.size(), html.find("</script>", a) - a - open.size()));
  EXPECT_EQ(page.at("kind"), "keepaway");
  EXPECT_EQ(page.at("robots").size(), 5u);
  ASSERT_EQ(page.at("episodes").size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& ep = page["episodes"][i];
    const std::string caption = ep.at("caption");
    SCOPED_TRACE(caption);
    EXPECT_EQ(ep.at("episode"), i / 2 + 1);
    EXPECT_NE(caption.find(i % 2 == 0 ? "learned keepers" : "hand_coded keepers"),
              std::string::npos);
    EXPECT_GT(ep.at("n").get<int>(), 10);
    int passes = 0, steals = 0;
    for (const auto& ev : ep.at("events")) {
      passes += ev[1] == "possession";
      if (ev[1] == "steal") {
        ++steals;
        EXPECT_EQ(ev[0].get<int>(), ep.at("n").get<int>() - 1);
        EXPECT_EQ(ev[2], 1);
      }
    }
    const auto p = caption.find(" passes");
    ASSERT_NE(p, std::string::npos);
    EXPECT_EQ(std::to_string(passes),
              caption.substr(caption.rfind(' ', p - 1) + 1, p - caption.rfind(' ', p - 1) - 1));
    EXPECT_EQ(steals, caption.find("a taker got the ball") != std::string::npos ? 1 : 0);
  }
  // A kick-off past the evaluation episodes is refused.
  EXPECT_EQ(run_pitch("render " + run.string() + " --episodes 9 --quiet").exit_code, 2);
  // Periodic checkpoints change nothing of the run (its weights are checkpointed; the resume
  // is tested byte for byte in train_job_test).
  const fs::path ck = dir.path() / "ck";
  r = run_pitch("train " + world + " --out " + ck.string() +
                " --quiet --set training.episodes=40 --set experiment.eval_episodes=5 --set "
                "training.checkpoint_every=5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(ck / "metrics.csv"), slurp(run / "metrics.csv"));
  // The weights file's 32-byte header holds the world hash, which the checkpoint key changes,
  // and so does its checksum (the last 8 bytes): the weights between them are the same.
  const std::string wc = slurp(ck / "weights.lweights"), wr = slurp(run / "weights.lweights");
  ASSERT_EQ(wc.size(), wr.size());
  ASSERT_GT(wc.size(), 40u);
  EXPECT_EQ(wc.substr(32, wc.size() - 40), wr.substr(32, wr.size() - 40));
  EXPECT_FALSE(fs::exists(ck / "checkpoint.json"));
}

}  // namespace
}  // namespace pitch::testing
