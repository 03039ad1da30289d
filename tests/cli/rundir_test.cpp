// The run-directory layer against hostile input (docs/reliability.md): the one output-directory
// rule, names that would escape runs/, strict and cross-checked readers of every file pitch
// reads back, and directories left by a command killed at any moment. Each test fails on a
// pitch that deletes a user's directory, crashes, or accepts a corrupt run.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;
const std::string kSource = PITCH_SOURCE_DIR;
const std::string kWindy = kSource + "/worlds/gridworld/windy.yaml";
const std::string kBall = kSource + "/worlds/ball_finding_402.yaml";

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

/// Exit 2, one line on stderr holding every needle.
void expect_refusal(const CommandResult& r, std::initializer_list<std::string> needles) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  for (const auto& n : needles) EXPECT_NE(r.err.find(n), std::string::npos) << n << " in " << r.err;
}

void put(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// A finished ball-finding run (5 episodes, episodes 1 and 5 recorded), trained once per
/// test binary and copied for each corruption.
const fs::path& ball_run() {
  static TempDir dir("rundir_ball");
  static const fs::path run = [] {
    const fs::path r = dir.path() / "run";
    const CommandResult t = run_pitch("train " + kBall +
                                      " --episodes 5 --seed 3 --record-episodes 1,last --quiet "
                                      "--out " +
                                      r.string());
    EXPECT_EQ(t.exit_code, 0) << t.err;
    return r;
  }();
  return run;
}

fs::path copy_of(const fs::path& run, const fs::path& to) {
  fs::copy(run, to, fs::copy_options::recursive);
  return to;
}

TEST(OutputDir, AUsersDirectoryWithAnyManifestJsonIsNeverDeleted) {
  TempDir tmp("rundir_foreign");
  const fs::path mine = tmp.path() / "mine";
  fs::create_directories(mine);
  put(mine / "manifest.json", "{\"name\": \"my project\"}\n");
  put(mine / "notes.txt", "keep me");
  expect_refusal(run_pitch("train " + kWindy + " --episodes 2 --quiet --out " + mine.string()),
                 {mine.string(), "not a pitch run directory", "manifest.json"});
  EXPECT_EQ(slurp(mine / "notes.txt"), "keep me");
  // A pitch manifest of another kind (a sweep's) is not a run's either.
  put(mine / "manifest.json",
      "{\"format\": \"pitch-manifest\", \"what\": \"sweep\", \"pitch_version\": \"0\"}");
  expect_refusal(run_pitch("train " + kWindy + " --episodes 2 --quiet --out " + mine.string()),
                 {"sweep directory, not a run directory"});
  EXPECT_EQ(slurp(mine / "notes.txt"), "keep me");
  // Its own run directory pitch replaces.
  const fs::path run = tmp.path() / "run";
  ASSERT_EQ(run_pitch("train " + kWindy + " --episodes 2 --quiet --out " + run.string()).exit_code,
            0);
  put(run / "stale.txt", "from the first run");
  ASSERT_EQ(run_pitch("train " + kWindy + " --episodes 3 --quiet --out " + run.string()).exit_code,
            0);
  EXPECT_FALSE(fs::exists(run / "stale.txt"));
}

TEST(OutputDir, ReportIntoAUsersDirectoryIsRefused) {
  TempDir tmp("rundir_report");
  const fs::path run = copy_of(ball_run(), tmp.path() / "run");
  const fs::path mine = tmp.path() / "mine";
  fs::create_directories(mine);
  put(mine / "report.md", "my own report");
  expect_refusal(run_pitch("report " + run.string() + " --quiet --out " + mine.string()),
                 {mine.string(), "not a pitch report directory"});
  EXPECT_EQ(slurp(mine / "report.md"), "my own report");
  // A report directory pitch wrote it replaces.
  const fs::path out = tmp.path() / "report";
  ASSERT_EQ(run_pitch("report " + run.string() + " --quiet --out " + out.string()).exit_code, 0);
  EXPECT_NE(slurp(out / "manifest.json").find("\"report\""), std::string::npos);
  const CommandResult again =
      run_pitch("report " + run.string() + " --quiet --out " + out.string());
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

TEST(OutputDir, OutNamingARegularFileIsALocatedRefusal) {
  TempDir tmp("rundir_file");
  const fs::path run = copy_of(ball_run(), tmp.path() / "run");
  const fs::path file = tmp.path() / "afile";
  put(file, "x");
  expect_refusal(run_pitch("eval " + run.string() + " --quiet --out " + file.string()),
                 {file.string(), "not a directory"});
  expect_refusal(run_pitch("render " + run.string() + " --quiet --out " + file.string()),
                 {file.string(), "not a directory"});
  expect_refusal(run_pitch("eval " + run.string() + " --quiet --out " + (file / "sub").string()),
                 {file.string(), "not a directory"});
  EXPECT_EQ(slurp(file), "x");
  // eval and render into directories of their own.
  EXPECT_EQ(
      run_pitch("eval " + run.string() + " --quiet --out " + (tmp.path() / "e").string()).exit_code,
      0);
  EXPECT_TRUE(fs::exists(tmp.path() / "e" / "eval.json"));
  EXPECT_EQ(
      run_pitch("eval " + run.string() + " --quiet --out " + (tmp.path() / "e").string()).exit_code,
      0);
}

TEST(OutputDir, NamesThatBecomePathsCannotEscapeRuns) {
  TempDir tmp("rundir_escape");
  const fs::path cwd = tmp.path() / "a" / "b";
  fs::create_directories(cwd);
  for (const std::string name : {"../../escaped", "sub/dir", ".hidden", ""}) {
    SCOPED_TRACE(name);
    const CommandResult r =
        run_pitch("train " + kWindy + " --episodes 2 --quiet --set 'name=\"" + name + "\"'", cwd);
    expect_refusal(r, {"name", "cannot name a"});
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "escaped-sarsa-1"));
  EXPECT_FALSE(fs::exists(cwd / "runs"));
  // A sweep's name and job ids become paths too.
  put(tmp.path() / "s.yaml",
      "name: \"..\"\nworld: " + kWindy + "\nset: {training.episodes: 2}\nseeds: [1]\n");
  expect_refusal(run_pitch("sweep " + (tmp.path() / "s.yaml").string() + " --quiet", cwd),
                 {"s.yaml", "cannot name a sweep"});
  EXPECT_FALSE(fs::exists(tmp.path() / "a" / "sweep-.."));
}

TEST(RunReaders, EveryFileIsCheckedAndCrossChecked) {
  TempDir tmp("rundir_readers");
  struct Case {
    std::string name;
    std::function<void(const fs::path&)> corrupt;
    std::vector<std::string> needles;
  };
  const std::vector<Case> cases = {
      {"metrics header only",
       [](const fs::path& r) {
         const std::string m = slurp(r / "metrics.csv");
         put(r / "metrics.csv", m.substr(0, m.find('\n') + 1));
       },
       {"metrics.csv:1:", "0 episode rows", "/episodes"}},
      {"metrics with 2 of 5 rows",
       [](const fs::path& r) {
         std::string m = slurp(r / "metrics.csv");
         std::size_t at = 0;
         for (int i = 0; i < 3; ++i) at = m.find('\n', at) + 1;
         put(r / "metrics.csv", m.substr(0, at));
       },
       {"metrics.csv:3:", "2 episode rows"}},
      {"summary with a string for a number",
       [](const fs::path& r) {
         auto s = nlohmann::json::parse(slurp(r / "summary.json"));
         s["wall_seconds"] = "fast";
         put(r / "summary.json", s.dump());
       },
       {"summary.json: /wall_seconds: must be a number"}},
      {"summary episodes disagree",
       [](const fs::path& r) {
         auto s = nlohmann::json::parse(slurp(r / "summary.json"));
         s["episodes"] = 100;
         put(r / "summary.json", s.dump());
       },
       {"summary.json: /episodes"}},
      {"summary.json a link to a device",
       [](const fs::path& r) {
         fs::remove(r / "summary.json");
         fs::create_symlink("/dev/zero", r / "summary.json");
       },
       {"summary.json: not a regular file"}},
      {"empty manifest",
       [](const fs::path& r) { put(r / "manifest.json", ""); },
       {"manifest.json", "not valid JSON"}},
      {"manifest of no run",
       [](const fs::path& r) { put(r / "manifest.json", "{\"name\": \"mine\"}"); },
       {"manifest.json", "not a pitch manifest"}},
      {"config.yaml changed after training",
       [](const fs::path& r) {
         put(r / "config.yaml", slurp(r / "config.yaml") + "\n# edited\n");
         std::string c = slurp(r / "config.yaml");
         const auto at = c.find("seed: 3");
         if (at != std::string::npos) c.replace(at, 7, "seed: 4");
         put(r / "config.yaml", c);
       },
       {"manifest.json: /world_content_hash"}},
      {"trajectory of an episode never recorded",
       [](const fs::path& r) {
         fs::copy_file(r / "trajectories" / "episode_0001.csv",
                       r / "trajectories" / "episode_0003.csv");
       },
       {"episode_0003.csv", "never recorded"}},
      {"recorded trajectory missing",
       [](const fs::path& r) { fs::remove(r / "trajectories" / "episode_0005.csv"); },
       {"trajectories", "recorded episode 5"}},
      {"trajectories folder missing",
       [](const fs::path& r) { fs::remove_all(r / "trajectories"); },
       {"trajectories", "missing"}},
  };
  int n = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path run = copy_of(ball_run(), tmp.path() / ("r" + std::to_string(n++)));
    c.corrupt(run);
    for (const std::string cmd : {"render", "eval", "report"}) {
      SCOPED_TRACE(cmd);
      const std::string extra =
          cmd == "report" ? " --out " + (tmp.path() / ("o" + std::to_string(n))).string() : "";
      const CommandResult r = run_pitch(cmd + " " + run.string() + " --quiet" + extra);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      EXPECT_EQ(lines(r.err), 1) << r.err;
      for (const auto& needle : c.needles)
        EXPECT_NE(r.err.find(needle), std::string::npos) << needle << " in " << r.err;
    }
    EXPECT_FALSE(fs::exists(tmp.path() / ("o" + std::to_string(n)))) << "nothing is written";
  }
  // The uncorrupted run passes all three.
  const fs::path good = copy_of(ball_run(), tmp.path() / "good");
  EXPECT_EQ(run_pitch("render " + good.string() + " --quiet").exit_code, 0);
  EXPECT_EQ(run_pitch("eval " + good.string() + " --quiet").exit_code, 0);
  EXPECT_EQ(run_pitch("report " + good.string() + " --quiet --out " + (tmp.path() / "rep").string())
                .exit_code,
            0);
}

TEST(KilledAnyMoment, WhatAKilledStartLeavesIsRestartableWithTheSameOut) {
  TempDir tmp("rundir_killed");
  // Every state a run directory passes through before its first checkpoint: created but empty,
  // a temporary file of the mark, the mark, the mark and config.yaml, the full manifest
  // being replaced; and a legacy write probe.
  const std::vector<std::pair<std::string, std::string>> states = {
      {"", ""},
      {"manifest.json.tmp.4242", "{\"format\": \"pitch-ma"},
      {".pitch-write-test", ""},
      {"config.yaml.tmp.17", "name: hal"},
  };
  int n = 0;
  for (const auto& [file, content] : states) {
    SCOPED_TRACE(file);
    const fs::path run = tmp.path() / ("k" + std::to_string(n++));
    fs::create_directories(run);
    if (!file.empty()) put(run / file, content);
    const CommandResult resume = run_pitch("train --resume " + run.string() + " --quiet");
    EXPECT_EQ(resume.exit_code, 2) << resume.err;
    EXPECT_EQ(lines(resume.err), 1) << resume.err;
    const CommandResult r =
        run_pitch("train " + kWindy + " --episodes 2 --quiet --out " + run.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(run / "summary.json"));
  }
  // Killed after the mark and config.yaml (before the full manifest): still pitch's.
  const fs::path run = tmp.path() / "marked";
  ASSERT_EQ(run_pitch("train " + kWindy + " --episodes 2 --quiet --out " + run.string()).exit_code,
            0);
  put(run / "manifest.json",
      "{\"format\": \"pitch-manifest\", \"what\": \"run\", \"pitch_version\": \"0\", "
      "\"complete\": false}");
  fs::remove(run / "summary.json");
  put(run / "metrics.csv.tmp.99", "episode,st");
  expect_refusal(run_pitch("eval " + run.string()), {"no summary.json"});
  EXPECT_EQ(run_pitch("train " + kWindy + " --episodes 2 --quiet --out " + run.string()).exit_code,
            0);
  EXPECT_FALSE(fs::exists(run / "metrics.csv.tmp.99"));
}

}  // namespace
}  // namespace pitch::testing
