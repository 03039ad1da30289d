// sarsa-lambda (the linear learner over unit tiles) on the gridworlds and ball finding through
// the real `pitch` binary: lambda = 0 reproduces SARSA's files, lambda = 0.9 learns the windy
// gridworld in fewer decisions and finds the ball, the run's files serve eval, render and diff,
// runs are deterministic per seed, and keys that do not apply are refused at their location.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli_runner.h"
#include "tests/cli/metrics_csv.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;

const std::string kSource = PITCH_SOURCE_DIR;
const std::string kWindy = kSource + "/worlds/gridworld/windy.yaml";
const std::string kBall402 = kSource + "/worlds/ball_finding_402.yaml";
const std::string kLambda = " --set learning.algo=sarsa-lambda --set learning.lambda=";

nlohmann::json summary_of(const fs::path& run) {
  return nlohmann::json::parse(slurp(run / "summary.json"));
}

/// The values of metrics.csv column `name`.
std::vector<double> column(const fs::path& run, const std::string& name) {
  return pitch::testing::csv_column(slurp(run / "metrics.csv"), name);
}

/// A table file's values: the bytes after the 96-byte header, before the 8-byte checksum.
std::string table_payload(const fs::path& file) {
  const std::string all = slurp(file);
  EXPECT_GT(all.size(), 104u);
  return all.substr(96, all.size() - 104);
}

void train(const std::string& args) {
  const CommandResult r = run_pitch("train " + args + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
}

TEST(SarsaLambdaCli, LambdaZeroReproducesSarsaFileForFile) {
  TempDir dir("sl_cli_zero");
  for (const auto& [world, episodes] :
       std::vector<std::pair<std::string, int>>{{kWindy, 200}, {kBall402, 40}}) {
    SCOPED_TRACE(world);
    const fs::path a = dir.path() / "sarsa", b = dir.path() / "lambda0";
    fs::remove_all(a);
    fs::remove_all(b);
    const std::string common = world + " --episodes " + std::to_string(episodes) + " --out ";
    train(common + a.string());
    train(common + b.string() + kLambda + "0");
    EXPECT_EQ(slurp(a / "metrics.csv"), slurp(b / "metrics.csv"));
    // The weights are float values, and q.qtable is them: SARSA's table value for value (the
    // header differs in the algorithm and the world hash only).
    EXPECT_EQ(table_payload(a / "q.qtable"), table_payload(b / "q.qtable"));
    // The same decisions in the same states.
    EXPECT_EQ(slurp(a / "q.visits.csv"), slurp(b / "q.visits.csv"));
    const auto sa = summary_of(a), sb = summary_of(b);
    EXPECT_EQ(sb["algo"], "sarsa-lambda");
    for (const char* key : {"decisions", "successes", "greedy_steps", "greedy_success"})
      EXPECT_EQ(sa[key], sb[key]) << key;
    for (const char* key : {"greedy_path", "greedy_area_path"}) {
      if (sa.contains(key)) {
        EXPECT_EQ(sa[key], sb[key]) << key;
      }
    }
    // Weights, traces (doubles) and the float table: 20 bytes per (state, action).
    EXPECT_EQ(sb["table_bytes"].get<std::uint64_t>(),
              20 * sb["states"].get<std::uint64_t>() * sb["actions"].get<std::uint64_t>());
  }
}

TEST(SarsaLambdaCli, LambdaPointNineLearnsTheWindyGridworldInFewerDecisions) {
  // Decisions over the first 50 episodes, seeds 1-3 (measured: SARSA 5140, 4613, 5084;
  // lambda 0.9 2828, 3342, 3081 with the shipped windy world: alpha 0.5, epsilon 0.1).
  TempDir dir("sl_cli_windy");
  double sarsa = 0, lambda = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string s = std::to_string(seed);
    const fs::path a = dir.path() / ("sarsa" + s), b = dir.path() / ("lambda" + s);
    train(kWindy + " --episodes 50 --seed " + s + " --out " + a.string());
    train(kWindy + " --episodes 50 --seed " + s + " --out " + b.string() + kLambda + "0.9");
    const auto sb = summary_of(b);
    EXPECT_EQ(sb["successes"], 50);  // every episode reaches the goal
    const double da = summary_of(a)["decisions"].get<double>();
    const double db = sb["decisions"].get<double>();
    EXPECT_LT(db, da) << "seed " << seed;
    sarsa += da;
    lambda += db;
  }
  EXPECT_LT(lambda, 0.75 * sarsa);
}

TEST(SarsaLambdaCli, BallFinding402FindsTheBallAndItsRunServesEvalRenderAndDiff) {
  TempDir dir("sl_cli_ball");
  const fs::path run = dir.path() / "lambda", sarsa = dir.path() / "sarsa";
  train(kBall402 + " --episodes 60 --seed 1 --out " + run.string() + kLambda + "0.9");
  const auto s = summary_of(run);
  EXPECT_EQ(s["optimal_steps"], 17);
  EXPECT_TRUE(s["greedy_success"].get<bool>());
  EXPECT_LE(s["greedy_steps"].get<int>(), 25);
  // From episode 20 on, the greedy path after every episode reaches the ball.
  const std::vector<double> greedy = column(run, "greedy_steps");
  ASSERT_EQ(greedy.size(), 60u);
  for (std::size_t e = 19; e < greedy.size(); ++e) EXPECT_GT(greedy[e], 0) << "episode " << e + 1;
  EXPECT_EQ(greedy.back(), s["greedy_steps"].get<double>());

  CommandResult r = run_pitch("eval " + run.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto e = nlohmann::json::parse(slurp(run / "eval.json"));
  EXPECT_EQ(e["start"]["steps"], s["greedy_steps"]);  // the same table, the same path
  r = run_pitch("render " + run.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(fs::file_size(run / "images" / "greedy.png"), 5000u);
  train(kBall402 + " --episodes 60 --seed 1 --out " + sarsa.string());
  r = run_pitch("diff " + sarsa.string() + " " + run.string() + " --out " +
                (dir.path() / "diff").string());
  // Exit 1: the runs differ; the tables and greedy paths of both are read and compared.
  ASSERT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("config learning.algo: A sarsa, B sarsa-lambda"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("greedy path: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tables: "), std::string::npos) << r.out;
}

TEST(SarsaLambdaCli, SameSeedIsBitIdenticalAndOtherSeedsDiffer) {
  TempDir dir("sl_cli_seeds");
  for (const auto& [world, episodes] :
       std::vector<std::pair<std::string, int>>{{kWindy, 40}, {kBall402, 15}}) {
    SCOPED_TRACE(world);
    const auto run = [&](const std::string& name, int seed) {
      const fs::path out = dir.path() / name;
      fs::remove_all(out);
      train(world + " --episodes " + std::to_string(episodes) + " --seed " + std::to_string(seed) +
            " --out " + out.string() + kLambda + "0.9");
      return slurp(out / "metrics.csv") + slurp(out / "q.qtable");
    };
    const std::string a = run("a", 3), b = run("b", 3), c = run("c", 4);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
  }
}

/// A refused command: exit 2, one line on stderr containing `needle`, no run directory.
void expect_refused(const std::string& args, const std::string& needle, const fs::path& out) {
  SCOPED_TRACE(args);
  const CommandResult r = run_pitch("train " + args + " --quiet --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(SarsaLambdaCli, KeysThatDoNotApplyAreRefusedWithTheirLocation) {
  TempDir dir("sl_cli_keys");
  const fs::path out = dir.path() / "run";
  const std::string sl = " --set learning.algo=sarsa-lambda";
  expect_refused(kWindy + sl + " --set learning.beta=0.5",
                 "--set:2:1: learning.beta: not used by learning.algo 'sarsa-lambda'", out);
  expect_refused(kBall402 + sl + " --set learning.entities=2",
                 "--set:2:1: learning.entities: not used by learning.algo 'sarsa-lambda'", out);
  expect_refused(kBall402 + sl + " --set learning.table=sparse",
                 "--set:2:1: learning.table: not used by learning.algo 'sarsa-lambda'", out);
  expect_refused(kWindy + sl + " --set learning.alpha=visits",
                 "--set:2:16: learning.alpha: sarsa-lambda keeps no visit counts", out);
  // 161604 states x 5 actions x 20 bytes = 16 MiB: over a limit of 8 (blamed on the grid, as
  // for a dense table).
  expect_refused(kBall402 + sl + " --set learning.max_table_mb=8",
                 "ball_finding_402.yaml:7:9: experiment.grid: a 20 x 20 grid has 161604 states x 5 "
                 "actions: its sarsa-lambda weights and traces (doubles) and Q table (floats) "
                 "need 16160400 bytes (16 MiB), over learning.max_table_mb = 8 MiB",
                 out);
  expect_refused(kWindy + " --set learning.lambda=0.5",
                 "--set:1:1: learning.lambda: not used by learning.algo 'sarsa'", out);
  expect_refused(kSource + "/worlds/shoot_vs_keeper.yaml" + sl,
                 "learning.algo: sarsa-lambda learns over tile-coded state variables", out);
  // In a world file: file:line:column of the key.
  std::ofstream(dir.path() / "w.yaml") << "extends: " << kWindy
                                       << "\nlearning:\n  algo: sarsa-lambda\n  lambda: 0.9\n"
                                          "  entities: 3\n";
  expect_refused((dir.path() / "w.yaml").string(),
                 (dir.path() / "w.yaml").string() +
                     ":5:3: learning.entities: not used by learning.algo 'sarsa-lambda'",
                 out);
}

}  // namespace
}  // namespace pitch::testing
