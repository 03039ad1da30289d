// `pitch check` and `pitch diff` in process through the library calls the commands make
// (worlds::load_checks, check::run_checks, check::diff_runs) on the physics: goldens are refused
// until recorded, update_golden writes them (naming them) and the next run passes; a deliberate
// change (a slower robot, another reward) fails the golden expectations by name with an overlay
// PNG; a golden of another world is refused before anything is written; the diff of a run with
// itself is identical, of two seeds and of a hand-made pair names the first differing episode.
// tests/check/check_cli_test.cpp keeps the binary's exit codes for bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/check/check_test_files.h"
#include "tests/runs/run_test_files.h"
#include "tools/check/check_run.h"
#include "tools/check/junit.h"
#include "tools/check/run_diff.h"
#include "tools/runs/request.h"
#include "worlds/check_loader.h"

namespace pitch::check {
namespace {

namespace fs = std::filesystem;
using runs::testing::slurp;

using pitch::testing::check_file;
using pitch::testing::write;
const std::string& kWorld = pitch::testing::kCheckWorld;

int count(const std::string& text, const std::string& word) {
  int n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

/// What a `pitch check` did: the exit code the command gives it (0 all hold, 1 one fails, 2
/// bad input), the error line, the report, and its outcome lines (check::outcome_line, then the
/// details of those that fail) as text.
struct Checked {
  int exit_code = 0;
  std::string err;
  CheckReport report;
  std::string out;
  /// Whether `file` (a path relative to the check directory) is among the overlay images.
  bool has_image(const fs::path& dir, const std::string& file) const {
    for (const auto& o : report.outcomes)
      for (const auto& i : o.images)
        if (i.lexically_relative(dir) == fs::path(file)) return true;
    return false;
  }
  /// The same for the replay pages.
  bool has_replay(const fs::path& dir, const std::string& file) const {
    for (const auto& o : report.outcomes)
      for (const auto& r : o.replays)
        if (r.lexically_relative(dir) == fs::path(file)) return true;
    return false;
  }
  int failed() const {
    int n = 0;
    for (const auto& o : report.outcomes) n += !o.passed;
    return n;
  }
};

/// `pitch check FILE --quiet --out OUT [--update-golden]` with both paths under `dir`.
Checked check(const fs::path& dir, const std::string& file, const std::string& out,
              bool update_golden = false) {
  Checked c;
  try {
    const std::vector<worlds::CheckFile> files{worlds::load_checks((dir / file).string())};
    CheckOptions options;
    options.out = dir / out;
    options.update_golden = update_golden;
    c.report = run_checks(files, options);
  } catch (...) {
    const runs::ErrorReport e = runs::report_error();
    c.exit_code = e.input ? 2 : 1;
    c.err = e.line;
    return c;
  }
  for (const auto& o : c.report.outcomes) {
    c.out += outcome_line(o) + "\n";
    if (!o.passed || o.drift)
      for (const auto& d : o.details) c.out += "     " + d + "\n";
  }
  c.exit_code = c.failed() > 0 ? 1 : 0;
  return c;
}

/// What a `pitch diff A B [--out OUT]` did: its exit code (0 identical, 1 differ, 2 bad input),
/// error line and findings.
struct Diffed {
  int exit_code = 0;
  std::string err;
  RunDiff diff;
  std::string out;  ///< the findings, one a line
};

Diffed diff(const fs::path& a, const fs::path& b, const fs::path& out = {}) {
  Diffed d;
  try {
    d.diff = diff_runs(a, b, out);
  } catch (...) {
    const runs::ErrorReport e = runs::report_error();
    d.exit_code = e.input ? 2 : 1;
    d.err = e.line;
    return d;
  }
  for (const auto& line : d.diff.lines) d.out += line + "\n";
  d.exit_code = d.diff.identical ? 0 : 1;
  return d;
}

class Checks : public ::testing::Test {
 protected:
  Checks() : dir_(runs::testing::fresh("checks")) {
    fs::create_directories(dir_);
    write(dir_ / "c.yaml", check_file("bf", kWorld, ""));
  }
  /// Records the goldens of c.yaml.
  void record() {
    const Checked r = check(dir_, "c.yaml", "out", true);
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  fs::path dir_;
};

TEST_F(Checks, GoldensAreRecordedOnlyWhenAskedAndTheNextRunPasses) {
  // No goldens yet: refused before anything is written.
  Checked r = check(dir_, "c.yaml", "out");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("c.yaml:8:23: checks.0.expect.1: no golden file"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--update-golden"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "out"));

  r = check(dir_, "c.yaml", "out", true);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::vector<std::string> updated;
  for (const auto& g : r.report.updated_goldens)
    updated.push_back(g.lexically_relative(dir_).string());
  EXPECT_EQ(updated.size(), 4u);
  for (const char* f : {"bf_s1.path", "bf_s2.path", "bf_s1.trajectory", "bf_s1.table"})
    EXPECT_NE(std::find(updated.begin(), updated.end(), std::string("golden/") + f), updated.end())
        << f;
  const std::string golden = slurp(dir_ / "golden" / "bf_s1.path");
  for (const char* key : {"pitch_version: ", "world: ball_finding_402", "world_hash: ", "seed: 1"})
    EXPECT_NE(golden.find(key), std::string::npos) << golden;
  EXPECT_NE(golden, slurp(dir_ / "golden" / "bf_s2.path"));  // seeds differ

  r = check(dir_, "c.yaml", "out");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(count(r.out, "\nPASS ") + (r.out.rfind("PASS ", 0) == 0), 5) << r.out;
  EXPECT_EQ(count(r.out, "FAIL "), 0) << r.out;
  EXPECT_NE(r.out.find("PASS bf: greedy path equals golden bf_s2.path (seed 2): equal"),
            std::string::npos)
      << r.out;

  // Asked again with nothing changed: nothing is rewritten.
  r = check(dir_, "c.yaml", "out", true);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.report.updated_goldens.empty());
  EXPECT_EQ(slurp(dir_ / "golden" / "bf_s1.path"), golden);

  // Same check, same seed: bit-identical runs; the two seeds' runs differ.
  r = check(dir_, "c.yaml", "out2");
  EXPECT_EQ(r.exit_code, 0);
  const fs::path a = dir_ / "out" / "bf" / "runs";
  const fs::path b = dir_ / "out2" / "bf" / "runs";
  EXPECT_EQ(slurp(a / "default_s1" / "metrics.csv"), slurp(b / "default_s1" / "metrics.csv"));
  EXPECT_NE(slurp(a / "default_s1" / "metrics.csv"), slurp(a / "default_s2" / "metrics.csv"));
}

TEST_F(Checks, ADeliberateChangeFailsTheRightExpectationsWithAnOverlay) {
  record();
  // A slower robot keeps the area path (the grid absorbs it) but not the trajectory; another
  // step reward changes the learned path itself.
  struct Change {
    std::string set;
    bool path_fails;
  };
  for (const Change& change : {Change{", robot.max_wheel_speed: 0.6", false},
                               Change{", experiment.rewards.step: -3", true}}) {
    SCOPED_TRACE(change.set);
    write(dir_ / "changed.yaml", check_file("bf", kWorld, change.set));
    const Checked r = check(dir_, "changed.yaml", "changed");
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("PASS bf: successes >= 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FAIL bf: greedy trajectory within 0.01 m (Frechet) of golden "
                         "bf_s1.trajectory (seed 1): Frechet "),
              std::string::npos)
        << r.out;
    EXPECT_TRUE(r.has_image(dir_, "changed/images/bf_expect2_s1.png"));
    EXPECT_TRUE(r.has_replay(dir_, "changed/images/bf_expect2_s1.html"));
    EXPECT_NE(slurp(dir_ / "changed/images/bf_expect2_s1.html").find("<html"), std::string::npos);
    EXPECT_EQ(slurp(dir_ / "changed/images/bf_expect2_s1.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
    EXPECT_EQ(r.out.find("FAIL bf: greedy path equals golden bf_s1.path (seed 1): differs at "
                         "decision ") != std::string::npos,
              change.path_fails)
        << r.out;
    EXPECT_EQ(fs::exists(dir_ / "changed/images/bf_expect1_s1.png"), change.path_fails);
    EXPECT_NE(r.out.find("the check's overrides changed since the golden was made"),
              std::string::npos);
    EXPECT_NE(junit_xml(r.report, "2026-01-01T00:00:00", "host")
                  .find("<failure message=\"measured Frechet "),
              std::string::npos);
  }
}

TEST_F(Checks, AGoldenOfAnotherWorldIsRefused) {
  record();
  write(dir_ / "other.yaml",
        check_file("other", std::string(PITCH_SOURCE_DIR) + "/worlds/ball_finding_1602.yaml", ""));
  const Checked r = check(dir_, "other.yaml", "other");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("golden/bf_s1.path: made from another world content (world "
                       "ball_finding_402"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("refusing to compare"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "other"));
  EXPECT_TRUE(r.report.outcomes.empty());
}

/// The first 1-based episode at which column `name` of two metrics.csv texts differs (0: none).
int first_differing_episode(const std::string& a, const std::string& b, const std::string& name) {
  std::istringstream ia(a), ib(b);
  std::string la, lb;
  std::getline(ia, la);
  std::getline(ib, lb);
  int column = 0;
  {
    std::istringstream h(la);
    std::string cell;
    while (std::getline(h, cell, ',') && cell != name) ++column;
  }
  for (int episode = 1; std::getline(ia, la) && std::getline(ib, lb); ++episode) {
    auto cell = [&](const std::string& line) {
      std::istringstream s(line);
      std::string c;
      for (int i = 0; i <= column; ++i) std::getline(s, c, ',');
      return c;
    };
    if (cell(la) != cell(lb)) return episode;
  }
  return 0;
}

TEST_F(Checks, DiffOfARunWithItselfIsIdenticalAndOfTwoSeedsNamesTheFirstDivergence) {
  record();
  const fs::path runs = dir_ / "out/bf/runs";
  Diffed r = diff(runs / "default_s1", runs / "default_s1");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(r.diff.identical);

  r = diff(runs / "default_s1", runs / "default_s2", dir_ / "d");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("config seed: A 1, B 2"), std::string::npos) << r.out;
  const int first = first_differing_episode(slurp(runs / "default_s1/metrics.csv"),
                                            slurp(runs / "default_s2/metrics.csv"), "steps");
  ASSERT_GT(first, 0);
  EXPECT_NE(
      r.out.find("metrics.csv steps: first differs at episode " + std::to_string(first) + " "),
      std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(dir_ / "d" / "greedy_overlay.png").substr(0, 4), "\x89PNG");

  // A hand-made pair: the same run with one return changed in episode 5.
  fs::copy(runs / "default_s1", dir_ / "edited", fs::copy_options::recursive);
  std::string metrics = slurp(dir_ / "edited" / "metrics.csv");
  std::istringstream in(metrics);
  std::string line, out;
  for (int row = 0; std::getline(in, line); ++row) {
    if (row == 5) {  // episode 5: "5,steps,return,..."
      const auto c1 = line.find(',');
      const auto c2 = line.find(',', c1 + 1);
      const auto c3 = line.find(',', c2 + 1);
      line = line.substr(0, c2 + 1) + "123.5" + line.substr(c3);
    }
    out += line + "\n";
  }
  write(dir_ / "edited" / "metrics.csv", out);
  r = diff(runs / "default_s1", dir_ / "edited");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("metrics.csv return: first differs at episode 5 ("), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("B 123.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 12 episodes differ"), std::string::npos) << r.out;
  EXPECT_EQ(r.diff.lines.size(), 1u) << r.out;  // nothing else differs

  r = diff(runs / "default_s1", dir_ / "nowhere");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(Checks, DiffWeighsDifferingStatesByTheDecisionsMadeInThem) {
  record();
  const fs::path a = dir_ / "out/bf/runs/default_s1";
  const fs::path b = dir_ / "out/bf/runs/default_s2";
  // Every decision of a run is counted once, in the state it was made in.
  const nlohmann::json summary = nlohmann::json::parse(slurp(a / "summary.json"));
  const std::string visits = slurp(a / "q.visits.csv");
  ASSERT_EQ(visits.rfind("state,visits\n", 0), 0u) << visits;
  std::uint64_t total = 0;
  std::istringstream rows(visits.substr(visits.find('\n') + 1));
  for (std::string row; std::getline(rows, row);)
    total += std::stoull(row.substr(row.find(',') + 1));
  EXPECT_EQ(total, summary.at("decisions").get<std::uint64_t>());

  Diffed r = diff(a, b);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const std::string of_a = " of A's " + std::to_string(total) + " decisions and ";
  ASSERT_NE(r.out.find(of_a), std::string::npos) << r.out;
  // The most visited differing state, named first with both runs' counts.
  const std::string lead = "were made in them; most visited: ";
  const auto at = r.out.find(lead);
  ASSERT_NE(at, std::string::npos) << r.out;
  const std::string state =
      r.out.substr(at + lead.size(), r.out.find(' ', at + lead.size()) - at - lead.size());

  // A hand-made pair of visit files: A made 5 of its 20 decisions in that state (the other 15
  // in the last state, which neither run learned about), B all of its 1000.
  const fs::path ea = dir_ / "ea", eb = dir_ / "eb";
  fs::copy(a, ea, fs::copy_options::recursive);
  fs::copy(b, eb, fs::copy_options::recursive);
  const std::string last = std::to_string(summary.at("states").get<std::uint64_t>() - 1);
  write(ea / "q.visits.csv", "state,visits\n" + state + ",5\n" + last + ",15\n");
  write(eb / "q.visits.csv", "state,visits\n" + state + ",1000\n");
  r = diff(ea, eb);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("visit-weighted: 25% of A's 20 decisions and 100% of B's 1000 were made "
                       "in them; most visited: " +
                       state + " (A 5, B 1000)"),
            std::string::npos)
      << r.out;

  // A malformed visits file is a located refusal.
  write(eb / "q.visits.csv", "state,visits\n" + state + ",0\n");
  r = diff(ea, eb);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("q.visits.csv:2: a zero count"), std::string::npos) << r.err;
}

TEST_F(Checks, ATableBoundOnTheShareOfDecisionsInDifferingStates) {
  record();
  // Another step reward changes the learned table: the share of today's decisions made in the
  // states whose greedy action changed bounds the change, whatever their count.
  const std::string expect =
      "      - {golden_table: golden/bf_s1.table, max_visit_share: 0}\n"
      "      - {golden_table: golden/bf_s1.table, max_visit_share: 1}\n";
  write(dir_ / "share.yaml", "checks:\n  - name: bf\n    world: " + kWorld +
                                 "\n    set: {training.episodes: 12, experiment.rewards.step: -3}\n"
                                 "    seeds: [1, 2]\n    expect:\n" +
                                 expect);
  const Checked r = check(dir_, "share.yaml", "share");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json summary =
      nlohmann::json::parse(slurp(dir_ / "share/bf/runs/default_s1/summary.json"));
  const std::string today =
      " of today's " + std::to_string(summary.at("decisions").get<std::uint64_t>()) + " decisions";
  EXPECT_NE(r.out.find("FAIL bf: states whose greedy action differs from golden bf_s1.table hold "
                       "at most 0 of the decisions (seed 1): "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("PASS bf: states whose greedy action differs from golden bf_s1.table hold "
                       "at most 1 of the decisions (seed 1): "),
            std::string::npos)
      << r.out;
  EXPECT_EQ(count(r.out, today), 2) << r.out;
}

TEST_F(Checks, AGoldenPathOfAnotherGridFailsAndIsDrawnOnItsOwnGrid) {
  record();
  // The check's `set` now asks for 40 x 40 cells: the golden's areas number the 20 x 20 grid.
  write(dir_ / "finer.yaml",
        check_file("bf", kWorld, ", experiment.grid.cols: 40, experiment.grid.rows: 40"));
  const Checked r = check(dir_, "finer.yaml", "finer");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL bf: greedy path equals golden bf_s1.path (seed 1): the golden "
                       "numbers areas of a 20 x 20 grid, today's path a 40 x 40 grid: not "
                       "compared area by area; Frechet "),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(r.has_image(dir_, "finer/images/bf_expect1_s1.png"));
  EXPECT_EQ(slurp(dir_ / "finer/images/bf_expect1_s1.png").substr(0, 4), "\x89PNG");
  // Its table has other dimensions: nothing state by state to compare.
  EXPECT_NE(r.out.find("FAIL bf: "), std::string::npos);
  EXPECT_NE(r.out.find("the golden's is "), std::string::npos) << r.out;
}

}  // namespace
}  // namespace pitch::check
