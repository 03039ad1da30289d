// sarsa-lambda (the linear learner over unit tiles) on the gridworlds and ball finding, in
// process through the request layer the CLI uses (runs::plan_train, run_train, run_evaluate;
// tools/runs/request.h): lambda = 0 reproduces SARSA's files, lambda = 0.9 learns the windy
// gridworld in fewer decisions and finds the ball, the run's files serve eval, render and diff,
// runs are deterministic per seed, and keys that do not apply are refused at their location
// with the CLI's one line (runs::report_error).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "tests/cli/metrics_csv.h"
#include "tests/runs/run_test_files.h"
#include "tools/check/run_diff.h"
#include "tools/report/run_render.h"
#include "tools/runs/request.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;
using testing::fresh;
using testing::slurp;

const std::string kSource = PITCH_SOURCE_DIR;
const std::string kWindy = kSource + "/worlds/gridworld/windy.yaml";
const std::string kBall402 = kSource + "/worlds/ball_finding_402.yaml";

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

/// `pitch train WORLD --episodes N [--seed S] [--set ...] --out OUT` as its request.
TrainRequest request_of(const std::string& world, std::optional<std::int64_t> episodes,
                        std::optional<std::int64_t> seed, std::vector<std::string> sets,
                        const fs::path& out) {
  TrainRequest r;
  r.world.world = world;
  r.world.episodes = episodes;
  r.world.seed = seed;
  r.world.sets = std::move(sets);
  r.out = out;
  return r;
}

/// The sets of sarsa-lambda with `lambda`, after `more`.
std::vector<std::string> lambda_sets(const std::string& lambda,
                                     std::vector<std::string> more = {}) {
  more.push_back("learning.algo=sarsa-lambda");
  more.push_back("learning.lambda=" + lambda);
  return more;
}

void train(const std::string& world, int episodes, std::optional<std::int64_t> seed,
           const fs::path& out, std::vector<std::string> sets = {}) {
  SCOPED_TRACE(world);
  fs::remove_all(out);
  ASSERT_NO_THROW(run_train(plan_train(request_of(world, episodes, seed, std::move(sets), out))));
}

TEST(SarsaLambdaTrain, LambdaZeroReproducesSarsaFileForFile) {
  for (const auto& [world, episodes] :
       std::vector<std::pair<std::string, int>>{{kWindy, 200}, {kBall402, 40}}) {
    SCOPED_TRACE(world);
    const fs::path a = fresh("sl_zero/sarsa"), b = fresh("sl_zero/lambda0");
    train(world, episodes, std::nullopt, a);
    train(world, episodes, std::nullopt, b, lambda_sets("0"));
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

TEST(SarsaLambdaTrain, LambdaPointNineLearnsTheWindyGridworldInFewerDecisions) {
  // Decisions over the first 50 episodes, seeds 1-3 (measured: SARSA 5140, 4613, 5084;
  // lambda 0.9 2828, 3342, 3081 with the shipped windy world: alpha 0.5, epsilon 0.1).
  double sarsa = 0, lambda = 0;
  for (int seed = 1; seed <= 3; ++seed) {
    const std::string s = std::to_string(seed);
    const fs::path a = fresh("sl_windy/sarsa" + s), b = fresh("sl_windy/lambda" + s);
    train(kWindy, 50, seed, a);
    train(kWindy, 50, seed, b, lambda_sets("0.9"));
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

TEST(SarsaLambdaTrain, BallFinding402FindsTheBallAndItsRunServesEvalRenderAndDiff) {
  const fs::path run = fresh("sl_ball/lambda"), sarsa = fresh("sl_ball/sarsa");
  train(kBall402, 60, 1, run, lambda_sets("0.9"));
  const auto s = summary_of(run);
  EXPECT_EQ(s["optimal_steps"], 17);
  EXPECT_TRUE(s["greedy_success"].get<bool>());
  EXPECT_LE(s["greedy_steps"].get<int>(), 25);
  // From episode 20 on, the greedy path after every episode reaches the ball.
  const std::vector<double> greedy = column(run, "greedy_steps");
  ASSERT_EQ(greedy.size(), 60u);
  for (std::size_t e = 19; e < greedy.size(); ++e) EXPECT_GT(greedy[e], 0) << "episode " << e + 1;
  EXPECT_EQ(greedy.back(), s["greedy_steps"].get<double>());

  EvaluateRequest eval;
  eval.run = run;
  const EvaluateOutcome evaluated = run_evaluate(eval);
  ASSERT_EQ(evaluated.written, run / "eval.json");
  const auto e = nlohmann::json::parse(slurp(run / "eval.json"));
  EXPECT_EQ(e["start"]["steps"], s["greedy_steps"]);  // the same table, the same path
  EXPECT_EQ(e, evaluated.eval.result);
  report::render_run(run, {});
  EXPECT_GT(fs::file_size(run / "images" / "greedy.png"), 5000u);
  train(kBall402, 60, 1, sarsa);
  const check::RunDiff d = check::diff_runs(sarsa, run, fresh("sl_ball/diff"));
  // The runs differ; the tables and greedy paths of both are read and compared.
  ASSERT_FALSE(d.identical);
  std::string lines;
  for (const auto& l : d.lines) lines += l + "\n";
  EXPECT_NE(lines.find("config learning.algo: A sarsa, B sarsa-lambda"), std::string::npos)
      << lines;
  EXPECT_NE(lines.find("greedy path: "), std::string::npos) << lines;
  EXPECT_NE(lines.find("tables: "), std::string::npos) << lines;
}

TEST(SarsaLambdaTrain, SameSeedIsBitIdenticalAndOtherSeedsDiffer) {
  for (const auto& [world, episodes] :
       std::vector<std::pair<std::string, int>>{{kWindy, 40}, {kBall402, 15}}) {
    SCOPED_TRACE(world);
    const auto run = [&](const std::string& name, int seed) {
      const fs::path out = fresh("sl_seeds/" + name);
      train(world, episodes, seed, out, lambda_sets("0.9"));
      return slurp(out / "metrics.csv") + slurp(out / "q.qtable");
    };
    const std::string a = run("a", 3), b = run("b", 3), c = run("c", 4);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
  }
}

/// A refused request: bad input (the CLI's exit 2), one line containing `needle`, no run
/// directory.
void expect_refused(const std::string& world, const std::vector<std::string>& sets,
                    const std::string& needle, const fs::path& out) {
  SCOPED_TRACE(world + " " + (sets.empty() ? "" : sets.back()));
  try {
    run_train(plan_train(request_of(world, std::nullopt, std::nullopt, sets, out)));
    ADD_FAILURE() << "trained";
  } catch (...) {
    const ErrorReport e = report_error();
    EXPECT_TRUE(e.input) << e.line;
    EXPECT_EQ(std::count(e.line.begin(), e.line.end(), '\n'), 0) << e.line;
    EXPECT_NE(e.line.find(needle), std::string::npos) << e.line;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(SarsaLambdaTrain, KeysThatDoNotApplyAreRefusedWithTheirLocation) {
  const fs::path out = fresh("sl_keys/run");
  const std::string sl = "learning.algo=sarsa-lambda";
  expect_refused(kWindy, {sl, "learning.beta=0.5"},
                 "--set:2:1: learning.beta: not used by learning.algo 'sarsa-lambda'", out);
  expect_refused(kBall402, {sl, "learning.entities=2"},
                 "--set:2:1: learning.entities: not used by learning.algo 'sarsa-lambda'", out);
  expect_refused(kBall402, {sl, "learning.table=sparse"},
                 "--set:2:1: learning.table: not used by learning.algo 'sarsa-lambda'", out);
  expect_refused(kWindy, {sl, "learning.alpha=visits"},
                 "--set:2:16: learning.alpha: sarsa-lambda keeps no visit counts", out);
  // 161604 states x 5 actions x 20 bytes = 16 MiB: over a limit of 8 (blamed on the grid, as
  // for a dense table).
  expect_refused(kBall402, {sl, "learning.max_table_mb=8"},
                 "ball_finding_402.yaml:7:9: experiment.grid: a 20 x 20 grid has 161604 states x 5 "
                 "actions: its sarsa-lambda weights and traces (doubles) and Q table (floats) "
                 "need 16160400 bytes (16 MiB), over learning.max_table_mb = 8 MiB",
                 out);
  expect_refused(kWindy, {"learning.lambda=0.5"},
                 "--set:1:1: learning.lambda: not used by learning.algo 'sarsa'", out);
  expect_refused(kSource + "/worlds/shoot_vs_keeper.yaml", {sl},
                 "learning.algo: sarsa-lambda learns over tile-coded state variables", out);
  // In a world file: file:line:column of the key.
  const fs::path w = fresh("sl_keys/w.yaml");
  std::ofstream(w) << "extends: " << kWindy
                   << "\nlearning:\n  algo: sarsa-lambda\n  lambda: 0.9\n  entities: 3\n";
  expect_refused(w.string(), {},
                 w.string() + ":5:3: learning.entities: not used by learning.algo 'sarsa-lambda'",
                 out);
}

}  // namespace
}  // namespace pitch::runs
