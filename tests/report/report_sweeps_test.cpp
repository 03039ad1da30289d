// The decision report of real sweeps, in process through the library calls `pitch sweep` and
// `pitch report` make (runs::run_sweep_request, report::write_report): every section, valid
// non-blank images, numbers equal to the runs' own, one-factor comparisons, td0 apart, two
// sweeps as two problems, fixed baselines shown not compared, threshold shares, and the
// adversarial sweeps of issue 23. tests/report/report_cli_test.cpp keeps the binary's exit codes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "render/png_io.h"
#include "tests/runs/run_test_files.h"
#include "tools/report/report_document.h"
#include "tools/runs/request.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;
using runs::testing::slurp;

/// A fresh empty directory of this process (removed when the process ends).
class TempDir {
 public:
  explicit TempDir(const std::string& name) : path_(runs::testing::fresh(name)) {
    fs::create_directories(path_);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// What a front end's call did: the exit code the command line gives it (0; 1 a failed job or
/// a runtime error; 2 bad input) and its one error line (runs::report_error).
struct CommandResult {
  int exit_code = 0;
  std::string err;
};

template <class Call>
CommandResult call(const Call& f) {
  try {
    return {f(), ""};
  } catch (...) {
    const runs::ErrorReport e = runs::report_error();
    return {e.input ? 2 : 1, e.line};
  }
}

/// `pitch sweep FILE --quiet [--jobs N] --out OUT`.
CommandResult run_sweep(const fs::path& file, const fs::path& out, int jobs = 0) {
  return call([&] {
    runs::SweepRequest r;
    r.file = file;
    r.out = out;
    r.options.jobs = jobs;
    return runs::run_sweep_request(r).outcome.failed > 0 ? 1 : 0;
  });
}

/// `pitch report INPUTS... --quiet --out OUT`.
CommandResult run_report(const std::vector<fs::path>& inputs, const fs::path& out) {
  return call([&] {
    report::ReportOptions o;
    o.inputs = inputs;
    o.out = out;
    o.quiet = true;
    report::write_report(o);
    return 0;
  });
}

class Report : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir("report_cli");
    std::ofstream(tmp_->path() / "s.yaml")
        << "name: r\nworld: " PITCH_SOURCE_DIR
           "/worlds/ball_finding_402.yaml\n"
           "set: {training.episodes: 12, learning.table: sparse}\n"
           "vary:\n  algo:\n    key: learning.algo\n    values: [sarsa, optimized-sarsa]\n"
           "  areas:\n    values:\n      \"402\": {experiment.grid.cols: 20}\n"
           "      \"100\": {experiment.grid.cols: 10, experiment.grid.rows: 10}\n"
           "seeds: [1, 2, 3]\n";
    sweep_ = run_sweep(tmp_->path() / "s.yaml", tmp_->path() / "sweep");
    report_ = run_report({tmp_->path() / "sweep"}, tmp_->path() / "report");
  }
  static void TearDownTestSuite() { delete tmp_; }
  static fs::path dir() { return tmp_->path() / "report"; }
  static inline TempDir* tmp_ = nullptr;
  static inline CommandResult sweep_, report_;
};

TEST_F(Report, HasEverySection) {
  ASSERT_EQ(sweep_.exit_code, 0) << sweep_.err;
  ASSERT_EQ(report_.exit_code, 0) << report_.err;
  const std::string md = slurp(dir() / "report.md");
  const std::string html = slurp(dir() / "report.html");
  for (const char* s : {"# pitch decision report",
                        "## Experiment: ball_finding",
                        "### Learning curves",
                        "### Performance profiles",
                        "performance profile of converged_episode",
                        "performance profile of decisions_to_convergence",
                        "### Comparison",
                        "### Comparisons, one factor at a time",
                        "### Trajectories, policy maps",
                        "### Recommendation",
                        "## Runs",
                        "P(A better)",
                        "p (test)",
                        "Wilcoxon signed-rank",
                        "Holm p",
                        "min. detectable diff.",
                        "IQM",
                        "bootstrap",
                        "Kaplan-Meier",
                        "fastest convergence, per episode",
                        "fastest convergence, per environment step",
                        "lowest final steps",
                        "after equal episodes, not equal data",
                        "Declared no questions: r. Asked by default about the first factor",
                        "Exploratory comparisons",
                        "Budgets differ",
                        "Evidence:"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
  for (const char* s : {"<h3>Recommendation</h3>", "data:image/png;base64,", "<table>"})
    EXPECT_NE(html.find(s), std::string::npos) << s;
  EXPECT_EQ(html.find("src=\"images/"), std::string::npos) << "images are embedded";
  // Every run finds the ball in every episode: a constant series is a sentence, not a plot.
  EXPECT_NE(md.find("success: every episode of every run gives 1 (not drawn)."), std::string::npos);
  EXPECT_EQ(md.find("curve_success.png"), std::string::npos);
  // Optimized SARSA spends K = 4 copies of every episode: the curves are drawn per environment
  // step too.
  for (const char* s : {"curve_steps.png", "curve_steps_per_env_step.png", "policy_map.png",
                        "_visits.png", "episodes_overlay.png"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
}

TEST_F(Report, EveryImageIsAValidNonBlankPng) {
  ASSERT_EQ(report_.exit_code, 0) << report_.err;
  int images = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir() / "images")) {
    if (entry.path().extension() != ".png") continue;
    const render::Image img = render::read_png(entry.path());
    ASSERT_GT(img.width, 100);
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i + 3 < img.rgba.size() && colours.size() < 10; i += 4 * 97)
      colours.insert(std::uint32_t(img.rgba[i]) << 16 | img.rgba[i + 1] << 8 | img.rgba[i + 2]);
    EXPECT_GE(colours.size(), 3u) << entry.path();
    ++images;
  }
  EXPECT_GE(images, 4 + 4 * 3);  // curves; per configuration trajectories, policy map, visits
}

TEST_F(Report, NumbersEqualTheRunsSummaries) {
  ASSERT_EQ(report_.exit_code, 0) << report_.err;
  const auto report = nlohmann::json::parse(slurp(dir() / "report.json"));
  const auto index = nlohmann::json::parse(slurp(tmp_->path() / "sweep" / "index.json"));
  ASSERT_EQ(report["runs"].size(), 12u);
  const std::string md = slurp(dir() / "report.md");
  for (const auto& job : index["jobs"]) {
    const auto summary = nlohmann::json::parse(
        slurp(tmp_->path() / "sweep" / job["dir"].get<std::string>() / "summary.json"));
    bool found = false;
    for (const auto& run : report["runs"])
      if (run["id"] == job["id"]) {
        found = true;
        EXPECT_EQ(run["greedy_steps"], summary["greedy_steps"]);
        EXPECT_EQ(run["converged_episode"], summary["converged_episode"]);
        EXPECT_EQ(run["wall_seconds"], summary["wall_seconds"]);
      }
    EXPECT_TRUE(found) << job["id"];
    EXPECT_NE(md.find("| " + job["id"].get<std::string>() + " |"), std::string::npos);
  }
  // Each configuration's mean greedy_steps is the mean of its runs' summary values (a run
  // whose greedy path never reaches the ball, -1, has no value to average).
  for (const auto& c : report["experiments"][0]["configs"]) {
    double sum = 0;
    int n = 0, jobs = 0;
    for (const auto& job : index["jobs"])
      if (job["config"] == c["label"]) {
        ++jobs;
        if (job["summary"]["greedy_steps"].get<double>() < 0) continue;
        sum += job["summary"]["greedy_steps"].get<double>();
        ++n;
      }
    ASSERT_EQ(jobs, 3);
    if (n == 0) continue;
    EXPECT_DOUBLE_EQ(c["figures"]["greedy_steps"]["mean"].get<double>(), sum / n);
  }
}

TEST_F(Report, ComparesOnlyConfigurationsThatDifferInOneFactor) {
  ASSERT_EQ(report_.exit_code, 0) << report_.err;
  const auto report = nlohmann::json::parse(slurp(dir() / "report.json"));
  const auto& e = report["experiments"][0];
  std::map<std::string, nlohmann::json> values;
  for (const auto& c : e["configs"]) values[c["label"]] = c["values"];
  ASSERT_EQ(values.size(), 4u);  // 2 algorithms x 2 grids
  ASSERT_FALSE(e["comparisons"].empty());
  std::set<std::string> factors;
  for (const auto& cmp : e["comparisons"]) {
    const auto& a = values.at(cmp["a"]);
    const auto& b = values.at(cmp["b"]);
    int differ = 0;
    for (const auto& [k, v] : a.items()) differ += b.at(k) != v;
    EXPECT_EQ(differ, 1) << cmp.dump();
    EXPECT_NE(a.at(cmp["factor"].get<std::string>()), b.at(cmp["factor"].get<std::string>()));
    factors.insert(cmp["factor"]);
    const double lo = cmp["p_improvement_ci"][0], hi = cmp["p_improvement_ci"][1];
    EXPECT_GE(lo, 0.0);
    EXPECT_LE(hi, 1.0);
    // No question asks these: exploratory, in no family, no corrected p.
    EXPECT_TRUE(cmp["exploratory"].get<bool>()) << cmp.dump();
    EXPECT_TRUE(cmp["holm_p"].is_null()) << cmp.dump();
    // The sweep gives every configuration the same seeds: uncensored figures pair by seed.
    const bool censored = cmp["figure"] == "converged_episode" ||
                          cmp["figure"] == "decisions_to_convergence" ||
                          cmp["figure"] == "seconds_to_convergence";
    EXPECT_EQ(cmp["paired"].get<bool>(), !censored) << cmp.dump();
    if (cmp["paired"].get<bool>()) {
      EXPECT_EQ(cmp["test"], "wilcoxon_signed_rank");
      EXPECT_LE(cmp["mean_difference_ci"][0].get<double>(), cmp["mean_difference"].get<double>());
      EXPECT_GE(cmp["mean_difference_ci"][1].get<double>(), cmp["mean_difference"].get<double>());
    }
  }
  EXPECT_EQ(factors, (std::set<std::string>{"algo", "areas"}));
  for (const auto& r : e["recommendations"]) {
    if (r.contains("a")) {
      EXPECT_NE(values.at(r["a"]), values.at(r["b"]));
      EXPECT_GE(r["holm_p"].get<double>(), r["p_value"].get<double>() - 1e-12);
    }
  }
  // Without declared questions the defaults: the kind's "time to" figures on their axes and
  // its primary figure, about the first factor of the sweep file (algo), never about areas.
  std::vector<std::string> asked;
  for (const auto& b : report["bottom_line"]) {
    EXPECT_EQ(b["factor"], "algo") << b.dump();
    EXPECT_FALSE(b["declared"].get<bool>());
    asked.push_back(b["figure"]);
  }
  EXPECT_EQ(asked, (std::vector<std::string>{"converged_episode", "decisions_to_convergence",
                                             "final steps"}));
  // Counts stay counts: no interval of a figure reaches below zero.
  for (const auto& c : e["configs"]) {
    for (const auto& [name, f] : c["figures"].items()) {
      if (f.contains("ci_low") && name != "final return") {
        EXPECT_GE(f["ci_low"].get<double>(), 0.0) << name;
      }
    }
  }
}

/// Writes `sweep_yaml` as s.yaml in `tmp`, sweeps it (2 jobs) and reports on it; report.json,
/// or null with a test failure naming the command that failed.
nlohmann::json sweep_and_report(const TempDir& tmp, const std::string& sweep_yaml) {
  std::ofstream(tmp.path() / "s.yaml") << sweep_yaml;
  const CommandResult swept = run_sweep(tmp.path() / "s.yaml", tmp.path() / "sweep", 2);
  if (swept.exit_code != 0) {
    ADD_FAILURE() << "pitch sweep: " << swept.err;
    return nullptr;
  }
  const CommandResult reported = run_report({tmp.path() / "sweep"}, tmp.path() / "report");
  if (reported.exit_code != 0) {
    ADD_FAILURE() << "pitch report: " << reported.err;
    return nullptr;
  }
  return nlohmann::json::parse(slurp(tmp.path() / "report" / "report.json"));
}

TEST(ReportTd0, PredictionIsNotComparedWithControl) {
  // A gridworld sweep over sarsa, q-learning and td0: sarsa vs q-learning is an algorithm
  // comparison; td0 (state-value prediction) is compared with neither and the report says why.
  TempDir tmp("report_td0");
  const auto j =
      sweep_and_report(tmp, "name: t\nworld: " PITCH_SOURCE_DIR
                            "/worlds/gridworld/cliff.yaml\n"
                            "set: {training.episodes: 30}\n"
                            "vary:\n  algo:\n    key: learning.algo\n    values: [sarsa, "
                            "q-learning, td0]\n"
                            "seeds: [1, 2, 3]\n");
  ASSERT_FALSE(j.is_null());
  std::size_t compared = 0;
  for (const auto& e : j["experiments"])
    for (const auto& cmp : e["comparisons"]) {
      ++compared;
      EXPECT_EQ(cmp["a"].get<std::string>().find("td0"), std::string::npos) << cmp.dump();
      EXPECT_EQ(cmp["b"].get<std::string>().find("td0"), std::string::npos) << cmp.dump();
    }
  EXPECT_GT(compared, 0u);  // sarsa vs q-learning still compared
  EXPECT_NE(slurp(tmp.path() / "report" / "report.md").find("TD(0) (td0) learns state values"),
            std::string::npos);
}

TEST(ReportProblems, TwoSweepsAreTwoProblems) {
  // Two sweeps of one kind with the same factor and labels but other settings (other rewards,
  // here the cliff's fall reward): two experiments, each configuration with its own 3 runs, and
  // no comparison across them.
  TempDir tmp("report_problems");
  for (const char* name : {"a", "b"}) {
    std::ofstream(tmp.path() / (std::string(name) + ".yaml"))
        << "name: " << name << "\nworld: " PITCH_SOURCE_DIR "/worlds/gridworld/cliff.yaml\n"
        << "set: {training.episodes: 20"
        << (name[0] == 'b' ? ", experiment.rewards.cliff: -50" : "")
        << "}\nvary:\n  algo:\n    key: learning.algo\n    values: [sarsa, q-learning]\n"
           "seeds: [1, 2, 3]\n";
    const CommandResult swept =
        run_sweep(tmp.path() / (std::string(name) + ".yaml"), tmp.path() / name);
    ASSERT_EQ(swept.exit_code, 0) << swept.err;
  }
  const CommandResult reported =
      run_report({tmp.path() / "a", tmp.path() / "b"}, tmp.path() / "report");
  ASSERT_EQ(reported.exit_code, 0) << reported.err;
  const auto j = nlohmann::json::parse(slurp(tmp.path() / "report" / "report.json"));
  ASSERT_EQ(j["experiments"].size(), 2u);
  std::set<std::string> problems;
  for (const auto& e : j["experiments"]) {
    problems.insert(e["problem"].get<std::string>());
    for (const auto& c : e["configs"]) EXPECT_EQ(c["n"].get<int>(), 3) << c.dump();
    EXPECT_FALSE(e["comparisons"].empty());
  }
  EXPECT_EQ(problems, (std::set<std::string>{"a", "b"}));
}

TEST(ReportBaselines, FixedPoliciesAreShownNotCompared) {
  // The shooter's random and scripted goal rates are the same for every configuration by
  // design: the report shows them beside the learned one and compares only the learned figures.
  TempDir tmp("report_baselines");
  const auto j =
      sweep_and_report(tmp, "name: b\nworld: " PITCH_SOURCE_DIR
                            "/worlds/shoot_vs_keeper.yaml\n"
                            "set: {training.episodes: 10, experiment.eval_episodes: 4}\n"
                            "vary:\n  algo:\n    key: learning.algo\n    values: [sarsa, "
                            "q-learning]\n"
                            "seeds: [1, 2, 3]\n");
  ASSERT_FALSE(j.is_null());
  std::set<std::string> compared;
  for (const auto& cmp : j["experiments"][0]["comparisons"]) compared.insert(cmp["figure"]);
  EXPECT_TRUE(compared.count("goal_rate_greedy"));
  EXPECT_FALSE(compared.count("goal_rate_random"));
  EXPECT_FALSE(compared.count("goal_rate_scripted"));
  EXPECT_TRUE(j["experiments"][0]["configs"][0]["figures"].contains("goal_rate_random"));
}

TEST(ReportProfiles, ThresholdShareCountsTheRunsPastIt) {
  // Team play's goal difference has a natural threshold, 0 (the home team wins): the report
  // quotes the share of runs above it, which must be the count of the runs' own figures.
  TempDir tmp("report_profiles");
  const auto j =
      sweep_and_report(tmp, "name: p\nworld: " PITCH_SOURCE_DIR
                            "/worlds/confrontation_2v2_tabular.yaml\n"
                            "set: {training.episodes: 3, experiment.eval_episodes: 3}\n"
                            "vary:\n  algo:\n    key: learning.algo\n    values: [sarsa, "
                            "optimized-sarsa]\n"
                            "seeds: [1, 2, 3, 4]\n");
  ASSERT_FALSE(j.is_null());
  const auto& e = j["experiments"][0];
  ASSERT_TRUE(e["profiles"].contains("goal_difference")) << e["profiles"].dump();
  std::map<std::string, std::pair<int, int>> above;  // config -> (runs above 0, runs)
  for (const auto& run : j["runs"]) {
    const auto summary =
        nlohmann::json::parse(slurp(fs::path(run["dir"].get<std::string>()) / "summary.json"));
    auto& [k, n] = above[run["config"].get<std::string>()];
    k += summary["goal_difference"].get<double>() > 0.0;
    ++n;
  }
  ASSERT_EQ(above.size(), 2u);
  for (const auto& [config, kn] : above) {
    const auto& p = e["profiles"]["goal_difference"][config];
    EXPECT_DOUBLE_EQ(p["share"].get<double>(), double(kn.first) / kn.second) << config;
    EXPECT_EQ(p["threshold"].get<double>(), 0.0);
    EXPECT_LE(p["ci"][0].get<double>(), p["share"].get<double>());
    EXPECT_GE(p["ci"][1].get<double>(), p["share"].get<double>());
    EXPECT_GE(p["ci"][0].get<double>(), 0.0);
    EXPECT_LE(p["ci"][1].get<double>(), 1.0);
  }
  EXPECT_NE(
      slurp(tmp.path() / "report" / "report.md").find("Share of runs with goal_difference above 0"),
      std::string::npos);
}

// Adversarial sweeps (issue 23), real runs.
class ReportAdversarial : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    tmp_ = new TempDir("report_cli_adversarial");
    // One arm trained for a single episode: its greedy path loops or never reaches the ball in
    // most seeds (greedy_steps -1), the other (30 episodes) reaches it in every seed.
    std::ofstream(tmp_->path() / "fails.yaml")
        << "name: fails\nworld: " PITCH_SOURCE_DIR
           "/worlds/ball_finding_402.yaml\n"
           "set: {learning.table: sparse}\n"
           "vary:\n  budget:\n    values:\n      \"short\": {training.episodes: 1}\n"
           "      \"long\": {training.episodes: 30}\n"
           "seeds: [1, 2, 3, 4, 5, 6]\n";
    // Two algorithms, two episodes: no run converges, and optimized SARSA spends 4x the
    // environment steps (its K = 4 copies), so its censoring time is 4x larger.
    std::ofstream(tmp_->path() / "never.yaml")
        << "name: never\nworld: " PITCH_SOURCE_DIR
           "/worlds/ball_finding_402.yaml\n"
           "set: {learning.table: sparse, training.episodes: 2}\n"
           "vary:\n  algo:\n    key: learning.algo\n    values: [sarsa, optimized-sarsa]\n"
           "seeds: [1, 2, 3, 4, 5, 6, 7, 8]\n";
    // A 2 x 2 sweep declaring one question: algo on decisions_to_convergence at 402 areas.
    std::ofstream(tmp_->path() / "asked.yaml")
        << "name: asked\nworld: " PITCH_SOURCE_DIR
           "/worlds/ball_finding_402.yaml\n"
           "set: {learning.table: sparse, training.episodes: 12}\n"
           "vary:\n  algo:\n    key: learning.algo\n    values: [sarsa, optimized-sarsa]\n"
           "  areas:\n    values:\n      \"402\": {}\n"
           "      \"100\": {experiment.grid.cols: 10, experiment.grid.rows: 10}\n"
           "seeds: [1, 2, 3]\n"
           "questions:\n  - {figure: decisions_to_convergence, factor: algo, axis: "
           "per-environment-step, at: {areas: \"402\"}}\n";
    for (const char* name : {"fails", "never", "asked"}) {
      const fs::path dir = tmp_->path();
      const std::string n = name;
      const CommandResult swept = run_sweep(dir / (n + ".yaml"), dir / (n + "-sweep"));
      EXPECT_EQ(swept.exit_code, 0) << swept.err;
      const CommandResult reported = run_report({dir / (n + "-sweep")}, dir / (n + "-report"));
      EXPECT_EQ(reported.exit_code, 0) << reported.err;
    }
  }
  static void TearDownTestSuite() { delete tmp_; }
  static nlohmann::json report(const std::string& name) {
    return nlohmann::json::parse(slurp(tmp_->path() / (name + "-report") / "report.json"));
  }
  static inline TempDir* tmp_ = nullptr;
};

TEST_F(ReportAdversarial, AnArmWhoseGreedyPathMostlyFailsRanksWorseOnEveryGreedyFigure) {
  // The sweep is what the test needs: the short arm fails in most seeds.
  const nlohmann::json r = report("fails");
  int failed = 0;
  for (const auto& run : r["runs"])
    if (run["config"] == "short" && run["greedy_steps"] == -1) ++failed;
  ASSERT_GE(failed, 4);
  int greedy = 0;
  for (const auto& c : r["experiments"][0]["comparisons"]) {
    const std::string figure = c["figure"];
    if (figure.rfind("greedy", 0) != 0) continue;
    ++greedy;
    ASSERT_EQ(c["a"], "short");
    EXPECT_LT(c["p_improvement"].get<double>(), 0.5) << figure;  // never better
    EXPECT_TRUE(c["rank_only"].get<bool>()) << figure;
    EXPECT_TRUE(c["iqm_difference"].is_null()) << figure;  // no mean of failures
  }
  EXPECT_GE(greedy, 1);
  // The summary counts them and never shows -1.
  const auto& shortg = r["experiments"][0]["configs"][0]["figures"]["greedy_steps"];
  EXPECT_EQ(shortg["failed"].get<int>(), failed);
  EXPECT_EQ(shortg["reached"].get<int>(), 6 - failed);
  EXPECT_EQ(shortg["summary"], "median");
  const std::string md = slurp(tmp_->path() / "fails-report" / "report.md");
  EXPECT_NE(md.find(std::to_string(6 - failed) + " of 6 reached"), std::string::npos);
  EXPECT_NE(md.find("greedy path failed"), std::string::npos);
  EXPECT_EQ(md.find("| -1 |"), std::string::npos);
  EXPECT_EQ(md.find("-1 ["), std::string::npos);
}

TEST_F(ReportAdversarial, NoConvergedRunAndFourTimesTheBudgetIsNoEvidence) {
  const nlohmann::json r = report("never");
  for (const auto& run : r["runs"]) ASSERT_TRUE(run["converged_episode"].is_null());
  int time_to = 0;
  for (const auto& c : r["experiments"][0]["comparisons"]) {
    if (c["figure"] != "converged_episode" && c["figure"] != "decisions_to_convergence") continue;
    ++time_to;
    EXPECT_TRUE(c["no_events"].get<bool>()) << c["figure"];
    EXPECT_EQ(c["test"], "gehan");
    EXPECT_DOUBLE_EQ(c["p_value"].get<double>(), 1.0);
  }
  EXPECT_EQ(time_to, 2);
  // The default questions ask both: no evidence, outside any family.
  int asked = 0;
  for (const auto& q : r["bottom_line"])
    for (const auto& c : q["comparisons"]) {
      if (q["figure"] != "converged_episode" && q["figure"] != "decisions_to_convergence") continue;
      ++asked;
      EXPECT_EQ(c["evidence"], "none (no run got there)");
      EXPECT_FALSE(c["in_family"].get<bool>());
    }
  EXPECT_EQ(asked, 2);
  for (const auto& b : r["bottom_line"]) {
    if (b["figure"] != "decisions_to_convergence") continue;
    EXPECT_NE(b["sentence"].get<std::string>().find("cannot decide"), std::string::npos);
  }
}

TEST_F(ReportAdversarial, NoComparisonOrFamilyHoldsAWallClockFigure) {
  for (const char* name : {"fails", "never", "asked"}) {
    const nlohmann::json r = report(name);
    std::size_t in_family = 0;
    for (const auto& e : r["experiments"])
      for (const auto& c : e["comparisons"]) {
        const std::string figure = c["figure"];
        for (const char* clock : {"wall_seconds", "decisions_per_second",
                                  "physics_steps_per_second", "seconds_to_convergence"})
          EXPECT_NE(figure, clock) << name;
      }
    for (const auto& q : r["bottom_line"])
      for (const auto& c : q["comparisons"]) {
        in_family += c["in_family"].get<bool>();
        EXPECT_EQ(c["in_family"].get<bool>(),
                  c["evidence"] != "equal" && c["evidence"] != "none (no run got there)");
      }
    EXPECT_EQ(r["comparisons_in_family"].get<std::size_t>(), in_family) << name;
    std::size_t sizes = 0;
    for (const auto& f : r["families"]) {
      sizes += f["size"].get<std::size_t>();
      for (const char* clock : {"wall_seconds", "decisions_per_second", "seconds_to_convergence"})
        EXPECT_NE(f["figure"], clock) << name;
    }
    EXPECT_EQ(sizes, in_family) << name;
  }
}

TEST_F(ReportAdversarial, OneFamilyPerDeclaredQuestionAndNoUnaskedComparisonInAny) {
  // "asked" declares one question (algo on decisions_to_convergence at 402 areas) of a 2 x 2
  // sweep: its family is that one comparison; the other algo comparison (100 areas) and every
  // areas comparison are exploratory and in no family.
  const nlohmann::json r = report("asked");
  ASSERT_EQ(r["families"].size(), 1u) << r["families"].dump();
  EXPECT_EQ(r["families"][0]["figure"], "decisions_to_convergence");
  EXPECT_EQ(r["families"][0]["factor"], "algo");
  EXPECT_EQ(r["families"][0]["size"], 1);
  EXPECT_EQ(r["comparisons_in_family"], 1);
  ASSERT_EQ(r["bottom_line"].size(), 1u);
  const auto& q = r["bottom_line"][0];
  ASSERT_EQ(q["comparisons"].size(), 1u);
  EXPECT_EQ(q["comparisons"][0]["fixed"], (nlohmann::json{{"areas", "402"}}));
  EXPECT_DOUBLE_EQ(q["alpha"].get<double>(), 0.05);  // a family of one: power at 0.05
  // With the question's own family of one, the corrected p is its p.
  EXPECT_DOUBLE_EQ(q["comparisons"][0]["holm_p"].get<double>(),
                   q["comparisons"][0]["p_value"].get<double>());
  bool areas_seen = false;
  for (const auto& c : r["experiments"][0]["comparisons"]) {
    EXPECT_TRUE(c["exploratory"].get<bool>());
    EXPECT_TRUE(c["holm_p"].is_null());
    areas_seen |= c["factor"] == "areas";
  }
  EXPECT_TRUE(areas_seen) << "unasked comparisons stay in the tables";
}

TEST_F(ReportAdversarial, TheBottomLineHoldsExactlyTheDeclaredQuestions) {
  const nlohmann::json r = report("asked");
  const std::string md = slurp(tmp_->path() / "asked-report" / "report.md");
  const std::size_t start = md.find("## Bottom line"), end = md.find("\n## ", start + 1);
  ASSERT_NE(start, std::string::npos);
  const std::string bottom = md.substr(start, end - start);
  std::size_t bullets = 0;
  for (std::size_t at = bottom.find("\n- "); at != std::string::npos;
       at = bottom.find("\n- ", at + 1))
    ++bullets;
  EXPECT_EQ(bullets, 1u) << bottom;
  EXPECT_NE(bottom.find("fastest convergence, per environment step (decisions_to_convergence), "
                        "algo at areas = 402"),
            std::string::npos)
      << bottom;
  EXPECT_EQ(bottom.find("402 vs 100"), std::string::npos) << bottom;
  EXPECT_EQ(bottom.find("per second"), std::string::npos) << bottom;
  EXPECT_EQ(bottom.find("Declared no questions"), std::string::npos) << bottom;
  EXPECT_TRUE(r["bottom_line"][0]["declared"].get<bool>());
}

TEST_F(ReportAdversarial, TheBottomLineIsTheFirstSection) {
  const std::string md = slurp(tmp_->path() / "fails-report" / "report.md");
  EXPECT_EQ(md.find("## "), md.find("## Bottom line"));
  EXPECT_FALSE(report("fails")["bottom_line"].empty());
}

}  // namespace
}  // namespace pitch::testing
