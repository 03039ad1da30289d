// The pitch command line as a user meets it: good runs, bad input (one line, exit code 2,
// nothing already written lost). The determinism of the files a training writes is tested in
// process (tests/runs/train_determinism_test.cpp).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "render/png_io.h"

namespace pitch::testing {
namespace {

const std::string kSource = PITCH_SOURCE_DIR;
const std::string kWindy = kSource + "/worlds/gridworld/windy.yaml";
const std::string kField = kSource + "/worlds/msrs_field.yaml";

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

/// A bad command: exit 2, exactly one line on stderr containing `needle`, nothing on stdout.
void expect_usage_error(const std::string& args, const std::string& needle) {
  SCOPED_TRACE(args);
  const CommandResult r = run_pitch(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST(Cli, BadCommandLinesAreOneLineExitTwo) {
  expect_usage_error("", "A subcommand is required");
  expect_usage_error("fly", "unknown command 'fly'");
  expect_usage_error("validate", "world is required");
  expect_usage_error("validate /no/such/world.yaml", "/no/such/world.yaml: cannot open file");
  expect_usage_error("train " + kWindy + " --episodes abc", "--episodes");
  expect_usage_error("train " + kWindy + " --episodes -3", "--episodes");
  expect_usage_error("train " + kWindy + " --algo sarsaa", "--algo");
  expect_usage_error("train " + kWindy + " --set learning.alpha=2",
                     "--set:1:16: learning.alpha: must be in (0, 1], got 2");
  expect_usage_error("train " + kWindy + " --set experiment.wind=[1,2]",
                     "--set:1:17: experiment.wind: expected 10 entries (one per column), got 2");
  expect_usage_error("train " + kField, "no experiment section");
  expect_usage_error("simulate " + kField + " --drive fast", "--drive");
  expect_usage_error("simulate " + kField + " --seconds 0", "--seconds");
}

TEST(Cli, BadWorldFileNamesFileLineColumnAndKey) {
  TempDir dir("cli_badworld");
  std::ofstream(dir.path() / "w.yaml") << "name: w\nfield:\n  length: 4\n  widht: 2\n";
  const CommandResult r = run_pitch("validate " + (dir.path() / "w.yaml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (dir.path() / "w.yaml").string() +
                       ":4:3: field.widht: unknown key (did you mean 'width'?)\n");
}

TEST(Cli, ValidatePrintsASummary) {
  const CommandResult r = run_pitch("validate " + kField);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("field      4.00 x 2.80 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ok"), std::string::npos);
}

TEST(Cli, BadInputLeavesAnExistingRunUntouched) {
  TempDir dir("cli_keep");
  const auto run = dir.path() / "run";
  ASSERT_EQ(run_pitch("train " + kWindy + " --episodes 5 --quiet --out " + run.string()).exit_code,
            0);
  const std::string before = slurp(run / "metrics.csv");
  ASSERT_FALSE(before.empty());
  expect_usage_error(
      "train " + kWindy + " --episodes 5 --set learning.gamma=7 --out " + run.string(),
      "learning.gamma");
  EXPECT_EQ(slurp(run / "metrics.csv"), before);
  // A non-empty directory that is not a run is never written into.
  const auto other = dir.path() / "mine";
  std::filesystem::create_directories(other);
  std::ofstream(other / "notes.txt") << "keep me";
  expect_usage_error("train " + kWindy + " --episodes 5 --out " + other.string(),
                     "not a pitch run directory");
  EXPECT_EQ(slurp(other / "notes.txt"), "keep me");
}

TEST(Cli, TrainWritesTheRunDirectory) {
  TempDir dir("cli_train");
  const auto run = dir.path() / "run";
  const CommandResult r =
      run_pitch("train " + kWindy +
                " --episodes 1500 --seed 3 --quiet --set 'learning.alpha={start: 0.5, end: 0.05, "
                "decay: linear, episodes: 1000}' --out " +
                run.string());  // "long training": alpha decays, the greedy path is optimal
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"config.yaml", "manifest.json", "metrics.csv", "summary.json", "q.qtable"})
    EXPECT_TRUE(std::filesystem::exists(run / f)) << f;
  const std::string metrics = slurp(run / "metrics.csv");
  EXPECT_EQ(metrics.substr(0, metrics.find('\n')),
            "episode,steps,return,success,epsilon,env_steps,cliff_falls");
  EXPECT_EQ(lines(metrics), 1501);
  EXPECT_EQ(metrics.substr(metrics.find('\n') + 1, 2), "1,");  // episodes count from 1
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(summary["episodes"], 1500);
  EXPECT_EQ(summary["algo"], "sarsa");
  EXPECT_GT(summary["decisions"].get<int>(), 1500 * 15);
  EXPECT_TRUE(summary["greedy_success"].get<bool>());
  EXPECT_EQ(summary["greedy_steps"].get<int>(), 15);  // the optimum of the windy gridworld
  EXPECT_EQ(summary["greedy_path"].size(), 16u);
  EXPECT_EQ(summary["greedy_path"].back(), nlohmann::json::parse("[3, 7]"));
  const auto manifest = nlohmann::json::parse(slurp(run / "manifest.json"));
  EXPECT_EQ(manifest["seed"], 3);
  EXPECT_EQ(manifest["world"], "windy");
  // The resolved config reloads to the same world.
  const CommandResult again = run_pitch("validate " + (run / "config.yaml").string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("seed       3"), std::string::npos) << again.out;
}

TEST(Cli, SimulatePrintsTheFinalHashLast) {
  TempDir dir("cli_sim");
  auto simulate = [&](const std::string& name, int seed, const std::string& drive) {
    const auto out = dir.path() / name;
    const CommandResult r =
        run_pitch("simulate " + kField + " --seconds 3 --quiet --drive " + drive + " --seed " +
                  std::to_string(seed) + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out.size(), 17u) << r.out;  // 16 hex digits and a newline
    EXPECT_EQ(lines(slurp(out / "snapshots.csv")), 1 + 180);
    return r.out;
  };
  const std::string a = simulate("a", 5, "random");
  EXPECT_EQ(a, simulate("b", 5, "random"));
  EXPECT_NE(a, simulate("c", 6, "random"));
  // chase with --seed is refused (no randomness): simulate_cli_test.cpp
}

TEST(Cli, SimulateAnyFieldAndFiveRobotsPerTeam) {
  TempDir dir("cli_5v5");
  std::string robots[2];
  for (int t = 0; t < 2; ++t)
    for (int i = 0; i < 5; ++i)
      robots[t] += std::string(i ? ", " : "") + "{start: [" + (t ? "0.8" : "-0.8") + ", " +
                   std::to_string(-0.8 + 0.4 * i) + ", " + (t ? "3.14" : "0") + "]}";
  std::ofstream(dir.path() / "big.yaml")
      << "extends: " << kField
      << "\nname: big\nfield: {length: 6.0, width: 2.2, goal: {width: 0.6}}\n"
      << "teams:\n  home: {robots: [" << robots[0] << "]}\n  away: {robots: [" << robots[1]
      << "]}\n";
  const CommandResult r =
      run_pitch("simulate " + (dir.path() / "big.yaml").string() +
                " --seconds 5 --drive chase --quiet --out " + (dir.path() / "s").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(dir.path() / "s" / "summary.json"));
  EXPECT_EQ(summary["faults"], 0);
  const std::string csv = slurp(dir.path() / "s" / "snapshots.csv");
  EXPECT_NE(csv.find("r9_omega"), std::string::npos);  // ten robots in the snapshots
}

TEST(Cli, SimulateWritesJsonLines) {
  TempDir dir("cli_jsonl");
  const CommandResult r =
      run_pitch("simulate " + kField + " --seconds 1 --format jsonl --every 10 --quiet --out " +
                (dir.path() / "s").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir.path() / "s" / "snapshots.jsonl");
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_TRUE(j.contains("ball"));
    EXPECT_EQ(j["robots"].size(), 1u);
    ++n;
  }
  EXPECT_EQ(n, 6);
}

}  // namespace
}  // namespace pitch::testing

namespace pitch::testing {
namespace {

const std::string kBallFinding402 = std::string(PITCH_SOURCE_DIR) + "/worlds/ball_finding_402.yaml";

TEST(CliBallFinding, TrainRenderEvalEndToEnd) {
  TempDir dir("cli_bf_e2e");
  const auto run = dir.path() / "run";
  const CommandResult r = run_pitch(
      "train " + kBallFinding402 +
      " --episodes 30 --quiet --render --record-episodes 1,10,last --out " + run.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(summary["optimal_steps"], 17);  // [-1.0, -0.5] to [1.0, 0.5] on 20 x 14 cm cells
  EXPECT_TRUE(summary["greedy_success"].get<bool>());
  EXPECT_LE(summary["greedy_steps"].get<int>(), 21);
  EXPECT_GT(summary["physics_steps"].get<long>(), summary["decisions"].get<long>());
  EXPECT_GT(summary["epoch_success_share"].get<double>(), 0.95);
  for (const char* f :
       {"episode_1.png", "episode_10.png", "episode_30.png", "episodes_overlay.png", "greedy.png"})
    EXPECT_GT(std::filesystem::file_size(run / "images" / f), 5000u) << f;
  EXPECT_FALSE(std::filesystem::exists(run / "images" / "episode_20.png"));
  // The training path is drawn in orange (0xE69F00), the greedy path in blue: episode 1's image
  // has many more orange pixels than the greedy image, where only the away goal pocket is orange.
  auto orange = [](const render::Image& img) {
    int n = 0;
    for (std::size_t i = 0; i + 3 < img.rgba.size(); i += 4)
      n += std::abs(img.rgba[i] - 0xE6) < 24 && std::abs(img.rgba[i + 1] - 0x9F) < 24 &&
           std::abs(img.rgba[i + 2] - 0x00) < 24;
    return n;
  };
  const render::Image first = render::read_png(run / "images" / "episode_1.png");
  const render::Image greedy = render::read_png(run / "images" / "greedy.png");
  EXPECT_EQ(first.width, 800);
  EXPECT_GT(orange(first), orange(greedy) + 300);

  // Rendering an episode that was not recorded is a usage error naming the recorded ones.
  const CommandResult missing = run_pitch("render " + run.string() + " --episodes 5");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("recorded: 1, 10, 30"), std::string::npos) << missing.err;

  const CommandResult eval = run_pitch("eval " + run.string() + " --quiet");
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const auto e = nlohmann::json::parse(slurp(run / "eval.json"));
  EXPECT_EQ(e["start"]["steps"], summary["greedy_steps"]);
  EXPECT_EQ(e["start"]["optimal_steps"], 17);

  // A run whose config.yaml was edited after training (its table is of another world) is
  // refused: manifest.json's world hash no longer matches, before the table is even read.
  std::filesystem::copy_file(run / "config.yaml", dir.path() / "config.bak");
  {
    std::string cfg = slurp(run / "config.yaml");
    cfg.replace(cfg.find("found: 10"), 9, "found: 11");
    std::ofstream(run / "config.yaml") << cfg;
  }
  const CommandResult other = run_pitch("eval " + run.string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("manifest.json: /world_content_hash"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("config.yaml was changed after training"), std::string::npos)
      << other.err;
}

}  // namespace
}  // namespace pitch::testing
