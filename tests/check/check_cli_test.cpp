// `pitch check` and `pitch diff` end to end through the binary on the physics: goldens are
// refused until recorded, --update-golden writes them (naming them) and the next run passes; a
// deliberate change (a slower robot, another reward) fails the golden expectations by name with
// an overlay PNG; a golden of another world is refused before anything is written; `pitch diff`
// of a run with itself is identical, of two seeds and of a hand-made pair names the first
// differing episode.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;

const std::string kWorld = std::string(PITCH_SOURCE_DIR) + "/worlds/ball_finding_402.yaml";

/// A check file of one check on the 402-area world, 12 episodes, seeds 1 and 2.
std::string check_file(const std::string& name, const std::string& world, const std::string& set) {
  return "checks:\n"
         "  - name: " +
         name +
         "\n"
         "    world: " +
         world +
         "\n"
         "    set: {training.episodes: 12" +
         set +
         "}\n"
         "    seeds: [1, 2]\n"
         "    expect:\n"
         "      - {figure: successes, at_least: 1}\n"
         "      - {golden_path: \"golden/bf_s{seed}.path\"}\n"
         "      - {golden_trajectory: golden/bf_s1.trajectory, within: 0.01}\n"
         "      - {golden_table: golden/bf_s1.table}\n";
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

int count(const std::string& text, const std::string& word) {
  int n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

class CheckCli : public ::testing::Test {
 protected:
  CheckCli() : dir_("check_cli") { write(dir_.path() / "c.yaml", check_file("bf", kWorld, "")); }
  /// Records the goldens of c.yaml.
  void record() {
    const CommandResult r =
        run_pitch("check c.yaml --update-golden --quiet --out out", dir_.path());
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  TempDir dir_;
};

TEST_F(CheckCli, GoldensAreRecordedOnlyWhenAskedAndTheNextRunPasses) {
  // No goldens yet: refused before anything is written.
  CommandResult r = run_pitch("check c.yaml --quiet --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("c.yaml:8:23: checks.0.expect.1: no golden file"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--update-golden"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_.path() / "out"));

  r = run_pitch("check c.yaml --update-golden --quiet --out out", dir_.path());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(count(r.out, "golden updated: "), 4) << r.out;
  for (const char* f : {"bf_s1.path", "bf_s2.path", "bf_s1.trajectory", "bf_s1.table"})
    EXPECT_NE(r.out.find(std::string("golden updated: golden/") + f), std::string::npos) << r.out;
  const std::string golden = slurp(dir_.path() / "golden" / "bf_s1.path");
  for (const char* key : {"pitch_version: ", "world: ball_finding_402", "world_hash: ", "seed: 1"})
    EXPECT_NE(golden.find(key), std::string::npos) << golden;
  EXPECT_NE(golden, slurp(dir_.path() / "golden" / "bf_s2.path"));  // seeds differ

  r = run_pitch("check c.yaml --quiet --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(count(r.out, "\nPASS ") + (r.out.rfind("PASS ", 0) == 0), 5) << r.out;
  EXPECT_EQ(count(r.out, "FAIL "), 0) << r.out;
  EXPECT_NE(r.out.find("PASS bf: greedy path equals golden bf_s2.path (seed 2): equal"),
            std::string::npos)
      << r.out;

  // Asked again with nothing changed: nothing is rewritten.
  r = run_pitch("check c.yaml --update-golden --quiet --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(count(r.out, "golden updated"), 0) << r.out;
  EXPECT_EQ(slurp(dir_.path() / "golden" / "bf_s1.path"), golden);

  // Same check, same seed: bit-identical runs; the two seeds' runs differ.
  r = run_pitch("check c.yaml --quiet --out out2", dir_.path());
  EXPECT_EQ(r.exit_code, 0);
  const fs::path a = dir_.path() / "out" / "bf" / "runs";
  const fs::path b = dir_.path() / "out2" / "bf" / "runs";
  EXPECT_EQ(slurp(a / "default_s1" / "metrics.csv"), slurp(b / "default_s1" / "metrics.csv"));
  EXPECT_NE(slurp(a / "default_s1" / "metrics.csv"), slurp(a / "default_s2" / "metrics.csv"));
}

TEST_F(CheckCli, ADeliberateChangeFailsTheRightExpectationsWithAnOverlay) {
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
    write(dir_.path() / "changed.yaml", check_file("bf", kWorld, change.set));
    const CommandResult r =
        run_pitch("check changed.yaml --quiet --out changed --junit changed.xml", dir_.path());
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("PASS bf: successes >= 1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("FAIL bf: greedy trajectory within 0.01 m (Frechet) of golden "
                         "bf_s1.trajectory (seed 1): Frechet "),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("image: changed/images/bf_expect2_s1.png"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("replay: changed/images/bf_expect2_s1.html"), std::string::npos) << r.out;
    EXPECT_NE(slurp(dir_.path() / "changed/images/bf_expect2_s1.html").find("<html"),
              std::string::npos);
    EXPECT_EQ(slurp(dir_.path() / "changed/images/bf_expect2_s1.png").substr(0, 8),
              "\x89PNG\r\n\x1a\n");
    EXPECT_EQ(r.out.find("FAIL bf: greedy path equals golden bf_s1.path (seed 1): differs at "
                         "decision ") != std::string::npos,
              change.path_fails)
        << r.out;
    EXPECT_EQ(fs::exists(dir_.path() / "changed/images/bf_expect1_s1.png"), change.path_fails);
    EXPECT_NE(r.out.find("the check's overrides changed since the golden was made"),
              std::string::npos);
    EXPECT_NE(slurp(dir_.path() / "changed.xml").find("<failure message=\"measured Frechet "),
              std::string::npos);
  }
}

TEST_F(CheckCli, AGoldenOfAnotherWorldIsRefused) {
  record();
  write(dir_.path() / "other.yaml",
        check_file("other", std::string(PITCH_SOURCE_DIR) + "/worlds/ball_finding_1602.yaml", ""));
  const CommandResult r = run_pitch("check other.yaml --quiet --out other", dir_.path());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("golden/bf_s1.path: made from another world content (world "
                       "ball_finding_402"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("refusing to compare"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_.path() / "other"));
  EXPECT_EQ(r.out, "");
}

TEST_F(CheckCli, BadInputIsExitTwo) {
  CommandResult r = run_pitch("check missing.yaml --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 2);
  write(dir_.path() / "bad.yaml", "checks:\n  - {name: x, world: " + kWorld +
                                      ", seeds: [1], expect: [{figure: nope, at_least: 1}]}\n");
  r = run_pitch("check bad.yaml --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'nope' is not a figure of ball_finding runs"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_.path() / "out"));
  r = run_pitch("check bad.yaml --jobs abc --out out", dir_.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--jobs: 'abc' is not a whole number in plain decimal digits"),
            std::string::npos)
      << r.err;
  // A JUnit file in a missing directory, an --out that is a directory of the user's.
  record();
  r = run_pitch("check c.yaml --quiet --out out --junit nowhere/j.xml", dir_.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--junit nowhere/j.xml: no such directory"), std::string::npos) << r.err;
  fs::create_directories(dir_.path() / "mine");
  write(dir_.path() / "mine" / "notes.txt", "keep");
  r = run_pitch("check c.yaml --quiet --out mine", dir_.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(slurp(dir_.path() / "mine" / "notes.txt"), "keep");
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

TEST_F(CheckCli, DiffOfARunWithItselfIsIdenticalAndOfTwoSeedsNamesTheFirstDivergence) {
  record();
  const std::string runs = "out/bf/runs/";
  CommandResult r = run_pitch("diff " + runs + "default_s1 " + runs + "default_s1", dir_.path());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("identical: ", 0), 0u) << r.out;

  r = run_pitch("diff " + runs + "default_s1 " + runs + "default_s2 --out d", dir_.path());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("config seed: A 1, B 2"), std::string::npos) << r.out;
  const int first =
      first_differing_episode(slurp(dir_.path() / runs / "default_s1/metrics.csv"),
                              slurp(dir_.path() / runs / "default_s2/metrics.csv"), "steps");
  ASSERT_GT(first, 0);
  EXPECT_NE(
      r.out.find("metrics.csv steps: first differs at episode " + std::to_string(first) + " "),
      std::string::npos)
      << r.out;
  EXPECT_EQ(slurp(dir_.path() / "d" / "greedy_overlay.png").substr(0, 4), "\x89PNG");

  // A hand-made pair: the same run with one return changed in episode 5.
  fs::copy(dir_.path() / runs / "default_s1", dir_.path() / "edited", fs::copy_options::recursive);
  std::string metrics = slurp(dir_.path() / "edited" / "metrics.csv");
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
  write(dir_.path() / "edited" / "metrics.csv", out);
  r = run_pitch("diff " + runs + "default_s1 edited", dir_.path());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("metrics.csv return: first differs at episode 5 ("), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("B 123.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 of 12 episodes differ"), std::string::npos) << r.out;
  EXPECT_EQ(count(r.out, "\n"), 1) << r.out;  // nothing else differs

  r = run_pitch("diff " + runs + "default_s1 nowhere", dir_.path());
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(CheckCli, DiffWeighsDifferingStatesByTheDecisionsMadeInThem) {
  record();
  const fs::path a = dir_.path() / "out/bf/runs/default_s1";
  const fs::path b = dir_.path() / "out/bf/runs/default_s2";
  // Every decision of a run is counted once, in the state it was made in.
  const nlohmann::json summary = nlohmann::json::parse(slurp(a / "summary.json"));
  const std::string visits = slurp(a / "q.visits.csv");
  ASSERT_EQ(visits.rfind("state,visits\n", 0), 0u) << visits;
  std::uint64_t total = 0;
  std::istringstream rows(visits.substr(visits.find('\n') + 1));
  for (std::string row; std::getline(rows, row);)
    total += std::stoull(row.substr(row.find(',') + 1));
  EXPECT_EQ(total, summary.at("decisions").get<std::uint64_t>());

  CommandResult r = run_pitch("diff " + a.string() + " " + b.string(), dir_.path());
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
  const fs::path ea = dir_.path() / "ea", eb = dir_.path() / "eb";
  fs::copy(a, ea, fs::copy_options::recursive);
  fs::copy(b, eb, fs::copy_options::recursive);
  const std::string last = std::to_string(summary.at("states").get<std::uint64_t>() - 1);
  write(ea / "q.visits.csv", "state,visits\n" + state + ",5\n" + last + ",15\n");
  write(eb / "q.visits.csv", "state,visits\n" + state + ",1000\n");
  r = run_pitch("diff ea eb", dir_.path());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("visit-weighted: 25% of A's 20 decisions and 100% of B's 1000 were made "
                       "in them; most visited: " +
                       state + " (A 5, B 1000)"),
            std::string::npos)
      << r.out;

  // A malformed visits file is a located refusal.
  write(eb / "q.visits.csv", "state,visits\n" + state + ",0\n");
  r = run_pitch("diff ea eb", dir_.path());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("q.visits.csv:2: a zero count"), std::string::npos) << r.err;
}

TEST_F(CheckCli, ATableBoundOnTheShareOfDecisionsInDifferingStates) {
  record();
  // Another step reward changes the learned table: the share of today's decisions made in the
  // states whose greedy action changed bounds the change, whatever their count.
  const std::string expect =
      "      - {golden_table: golden/bf_s1.table, max_visit_share: 0}\n"
      "      - {golden_table: golden/bf_s1.table, max_visit_share: 1}\n";
  write(dir_.path() / "share.yaml",
        "checks:\n  - name: bf\n    world: " + kWorld +
            "\n    set: {training.episodes: 12, experiment.rewards.step: -3}\n"
            "    seeds: [1, 2]\n    expect:\n" +
            expect);
  const CommandResult r = run_pitch("check share.yaml --quiet --out share", dir_.path());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json summary =
      nlohmann::json::parse(slurp(dir_.path() / "share/bf/runs/default_s1/summary.json"));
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

TEST_F(CheckCli, AGoldenPathOfAnotherGridFailsAndIsDrawnOnItsOwnGrid) {
  record();
  // The check's `set` now asks for 40 x 40 cells: the golden's areas number the 20 x 20 grid.
  write(dir_.path() / "finer.yaml",
        check_file("bf", kWorld, ", experiment.grid.cols: 40, experiment.grid.rows: 40"));
  const CommandResult r = run_pitch("check finer.yaml --quiet --out finer", dir_.path());
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FAIL bf: greedy path equals golden bf_s1.path (seed 1): the golden "
                       "numbers areas of a 20 x 20 grid, today's path a 40 x 40 grid: not "
                       "compared area by area; Frechet "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("image: finer/images/bf_expect1_s1.png"), std::string::npos) << r.out;
  EXPECT_EQ(slurp(dir_.path() / "finer/images/bf_expect1_s1.png").substr(0, 4), "\x89PNG");
  // Its table has other dimensions: nothing state by state to compare.
  EXPECT_NE(r.out.find("FAIL bf: "), std::string::npos);
  EXPECT_NE(r.out.find("the golden's is "), std::string::npos) << r.out;
}

}  // namespace
}  // namespace pitch::testing
