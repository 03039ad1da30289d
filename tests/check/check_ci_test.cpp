// `pitch check` as a CI pipeline runs it, end to end through the binary on the physics: a
// change that moves a greedy path along an equal-cost route (alpha 0.3 -> 0.7) passes as DRIFT
// (with its overlay) under `allow: equal_cost` and fails at the exact default; a change that
// lengthens it (alpha 0.3 -> 0.5, seed 2: 17 -> 19 decisions) fails;
// `--set` and `-k` change exactly what they say; a wall-clock expectation is refused; a device
// node named as the JUnit file or a golden is never replaced; `pitch diff --out` with a corrupt
// table writes nothing.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

#include "tests/cli/cli_runner.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;

const std::string kWorld = std::string(PITCH_SOURCE_DIR) + "/worlds/ball_finding_402.yaml";

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// One check on the 402-area world after 40 episodes (seeds 1 and 2), its golden paths at the
/// given tier.
std::string path_check(const std::string& allow) {
  return "checks:\n"
         "  - name: bf\n"
         "    world: " +
         kWorld +
         "\n"
         "    set: {training.episodes: 40}\n"
         "    seeds: [1, 2]\n"
         "    expect:\n"
         "      - {golden_path: \"golden/bf_s{seed}.path\"" +
         allow + "}\n";
}

class CheckCi : public ::testing::Test {
 protected:
  CheckCi() : dir_("check_ci") {}
  CommandResult pitch(const std::string& args) { return run_pitch(args, dir_.path()); }
  TempDir dir_;
};

TEST_F(CheckCi, AnEqualCostRouteDriftsALongerPathFails) {
  write(dir_.path() / "c.yaml", path_check(", allow: equal_cost"));
  write(dir_.path() / "exact.yaml", path_check(""));
  // Goldens at alpha 0.3: both seeds reach the ball in the optimal 17 decisions.
  CommandResult r =
      pitch("check c.yaml --update-golden --quiet --out rec --set learning.alpha=0.3");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;

  // Alpha 0.7: both seeds take other routes of the same 17 decisions: DRIFT, with overlays.
  r = pitch("check c.yaml --quiet --out o --set learning.alpha=0.7 --junit j.xml");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* seed : {"1", "2"}) {
    EXPECT_TRUE(contains(r.out, std::string("DRIFT bf: greedy path equals golden bf_s") + seed +
                                    ".path or is no worse (seed " + seed +
                                    "): differs at decision "))
        << r.out;
    EXPECT_TRUE(contains(r.out, std::string("     image: o/images/bf_expect0_s") + seed + ".png"))
        << r.out;
    EXPECT_EQ(
        slurp(dir_.path() / ("o/images/bf_expect0_s" + std::string(seed) + ".png")).substr(0, 4),
        "\x89PNG");
  }
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
  EXPECT_TRUE(contains(r.out, "no worse: reaches the ball in 17 decisions, the golden's 17"))
      << r.out;
  EXPECT_TRUE(contains(r.out, "2 of 2 expectations hold (0 failed, 2 of those holding drifted)"))
      << r.out;
  // In the JUnit file a drift is a passing test case with a note.
  const std::string xml = slurp(dir_.path() / "j.xml");
  EXPECT_TRUE(contains(xml,
                       "<property name=\"drift.0\" value=\"greedy path equals golden "
                       "bf_s1.path or is no worse (seed 1): differs at decision "))
      << xml;
  EXPECT_TRUE(contains(xml, "<system-out>DRIFT bf: ")) << xml;
  EXPECT_TRUE(contains(xml, "failures=\"0\"")) << xml;
  EXPECT_FALSE(contains(xml, "<failure")) << xml;

  // Alpha 0.5 (the world's): seed 1 keeps its path; seed 2 needs 19 decisions: longer, FAIL,
  // with its overlay.
  r = pitch("check c.yaml --quiet --out o4 --junit j.xml");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out,
                       "PASS bf: greedy path equals golden bf_s1.path or is no worse "
                       "(seed 1): equal (18 areas)"))
      << r.out;
  EXPECT_TRUE(contains(r.out,
                       "FAIL bf: greedy path equals golden bf_s2.path or is no worse "
                       "(seed 2): differs at decision "))
      << r.out;
  EXPECT_TRUE(contains(r.out, "worse: longer, 19 decisions, the golden's 17")) << r.out;
  EXPECT_TRUE(contains(r.out, "     image: o4/images/bf_expect0_s2.png")) << r.out;
  EXPECT_TRUE(fs::exists(dir_.path() / "o4/images/bf_expect0_s2.png"));
  EXPECT_TRUE(contains(slurp(dir_.path() / "j.xml"), "failures=\"1\""));

  // The default stays exact: the same equal-cost route fails.
  r = pitch("check exact.yaml --quiet --out o2 --set learning.alpha=0.7");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "FAIL bf: greedy path equals golden bf_s1.path (seed 1): differs"))
      << r.out;
  EXPECT_FALSE(contains(r.out, "DRIFT")) << r.out;

  // Unchanged conditions: both paths equal their goldens.
  r = pitch("check c.yaml --quiet --out o3 --set learning.alpha=0.3");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("DRIFT"), std::string::npos) << r.out;
}

TEST_F(CheckCi, AGridworldPathDriftsOnlyWithNoLowerReturn) {
  write(dir_.path() / "g.yaml",
        "checks:\n  - name: cliff\n    world: " + std::string(PITCH_SOURCE_DIR) +
            "/worlds/gridworld/cliff.yaml\n    seeds: [1]\n    expect:\n"
            "      - {golden_path: g.path, allow: equal_cost}\n");
  // SARSA at alpha 0.5: a 17-move path, return -17 (recorded in the golden).
  CommandResult r = pitch("check g.yaml --update-golden --quiet --out o");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(slurp(dir_.path() / "g.path"), "\nreturn: -17\n"));
  // Alpha 0.1: a shorter route with a higher return: DRIFT.
  r = pitch("check g.yaml --quiet --out o --set learning.alpha=0.1");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "DRIFT cliff: ")) << r.out;
  EXPECT_TRUE(contains(r.out, "return -15, the golden's -17")) << r.out;
  EXPECT_TRUE(fs::exists(dir_.path() / "o/images/cliff_expect0_s1.png"));
  // Alpha 0.9: the greedy path never reaches the goal: FAIL.
  r = pitch("check g.yaml --quiet --out o --set learning.alpha=0.9");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "worse: today's greedy path does not reach the goal")) << r.out;
  // A gridworld golden that records no return cannot be compared at equal cost.
  std::string golden = slurp(dir_.path() / "g.path");
  golden.erase(golden.find("return: -17\n"));
  write(dir_.path() / "g.path", golden);
  r = pitch("check g.yaml --quiet --out o2");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err,
                       "g.yaml:6:23: checks.0.expect.0: allow: equal_cost compares a "
                       "gridworld path's return"))
      << r.err;
  EXPECT_FALSE(fs::exists(dir_.path() / "o2"));
}

TEST_F(CheckCi, SetAndKChangeExactlyWhatTheySay) {
  std::string checks = "checks:\n";
  for (const char* name : {"alpha_one", "alpha_two", "beta"})
    checks += std::string("  - name: ") + name + "\n    world: " + kWorld +
              "\n    set: {training.episodes: 3}\n    seeds: [1]\n    expect:\n"
              "      - {figure: episodes, at_least: 1}\n";
  write(dir_.path() / "c.yaml", checks);

  // -k: only the matching checks train and are reported.
  CommandResult r = pitch("check c.yaml --quiet --out o -k 'alpha and not two'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "PASS alpha_one: ")) << r.out;
  EXPECT_FALSE(contains(r.out, "alpha_two")) << r.out;
  EXPECT_FALSE(contains(r.out, "beta")) << r.out;
  EXPECT_TRUE(fs::exists(dir_.path() / "o/alpha_one"));
  EXPECT_FALSE(fs::exists(dir_.path() / "o/alpha_two"));
  EXPECT_FALSE(fs::exists(dir_.path() / "o/beta"));
  r = pitch("check c.yaml --quiet --out o -k BETA");  // ignoring case, as pytest
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(contains(r.out, "PASS beta: ")) << r.out;
  EXPECT_FALSE(contains(r.out, "alpha")) << r.out;

  // --set applies to every check, after its own set, and is in the run's config and hash.
  r = pitch("check c.yaml --quiet --out base -k beta");
  ASSERT_EQ(r.exit_code, 0);
  r = pitch("check c.yaml --quiet --out o --set training.episodes=5 --set learning.alpha=0.25");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* name : {"alpha_one", "alpha_two", "beta"}) {
    const fs::path run = dir_.path() / "o" / name / "runs" / "default_s1";
    const std::string config = slurp(run / "config.yaml");
    EXPECT_TRUE(contains(config, "episodes: 5")) << name << config;
    EXPECT_TRUE(contains(config, "alpha: 0.25")) << name << config;
    const std::string metrics = slurp(run / "metrics.csv");
    EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'), 6) << name;  // header + 5
  }
  EXPECT_NE(slurp(dir_.path() / "o/beta/runs/default_s1/config.yaml"),
            slurp(dir_.path() / "base/beta/runs/default_s1/config.yaml"));

  // A bad --set is blamed on its flag, before anything is written.
  r = pitch("check c.yaml --quiet --out bad --set learning.alpah=0.3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--set:1:1: learning.alpah: unknown key")) << r.err;
  EXPECT_FALSE(fs::exists(dir_.path() / "bad"));
}

TEST_F(CheckCi, MachineDependentFiguresAreRefused) {
  for (const std::string& expect :
       {std::string("{figure: wall_seconds, at_most: 0.001}"),
        std::string("{figure: decisions_per_second, at_least: 1000}"),
        std::string("{figure: greedy_steps, at_most: physics_steps_per_second}")}) {
    write(dir_.path() / "c.yaml", "checks:\n  - name: a\n    world: " + kWorld +
                                      "\n    seeds: [1]\n    expect:\n      - " + expect + "\n");
    const CommandResult r = pitch("check c.yaml --quiet --out o");
    EXPECT_EQ(r.exit_code, 2) << expect;
    EXPECT_TRUE(contains(r.err, "c.yaml:6:9: checks.0.expect.0: '")) << r.err;
    EXPECT_TRUE(contains(r.err, "is measured on the machine's clock")) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_.path() / "o"));
  }
}

TEST_F(CheckCi, ADeviceNodeIsNeverReplaced) {
  if (::geteuid() != 0)
    GTEST_SKIP() << "making a device node (mknod) needs root; this test runs as uid "
                 << ::geteuid();
  // A character device like /dev/null, made in the test's own folder.
  const fs::path dev = dir_.path() / "dev.node";
  ASSERT_EQ(::mknod(dev.c_str(), S_IFCHR | 0666, ::makedev(1, 3)), 0) << "mknod failed";
  auto still_a_device = [&] {
    struct stat st {};
    return ::lstat(dev.c_str(), &st) == 0 && S_ISCHR(st.st_mode) && st.st_rdev == ::makedev(1, 3);
  };
  write(dir_.path() / "c.yaml", "checks:\n  - name: a\n    world: " + kWorld +
                                    "\n    set: {training.episodes: 3}\n    seeds: [1]\n"
                                    "    expect:\n      - {golden_path: dev.node}\n");
  // As the JUnit file (with and without recording goldens) and as the golden to record.
  for (const char* args :
       {"check c.yaml --quiet --out o --update-golden --junit dev.node",
        "check c.yaml --quiet --out o --update-golden", "check c.yaml --quiet --out o"}) {
    SCOPED_TRACE(args);
    const CommandResult r = pitch(args);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_TRUE(contains(r.err, "dev.node")) << r.err;
    EXPECT_TRUE(contains(r.err, "a character device")) << r.err;
    EXPECT_TRUE(still_a_device());
    EXPECT_FALSE(fs::exists(dir_.path() / "o")) << "trained before refusing";
  }
}

TEST_F(CheckCi, DiffWithACorruptTableWritesNothing) {
  write(dir_.path() / "c.yaml", "checks:\n  - name: a\n    world: " + kWorld +
                                    "\n    set: {training.episodes: 3}\n    seeds: [1, 2]\n"
                                    "    expect:\n      - {figure: episodes, at_least: 1}\n");
  ASSERT_EQ(pitch("check c.yaml --quiet --out o").exit_code, 0);
  const fs::path b = dir_.path() / "o/a/runs/default_s2";
  CommandResult r = pitch("diff o/a/runs/default_s1 o/a/runs/default_s2 --out d");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_TRUE(fs::exists(dir_.path() / "d/greedy_overlay.png"));
  fs::resize_file(b / "q.qtable", fs::file_size(b / "q.qtable") - 8);
  r = pitch("diff o/a/runs/default_s1 o/a/runs/default_s2 --out new");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "default_s2/q.qtable")) << r.err;
  EXPECT_FALSE(fs::exists(dir_.path() / "new"));
}

}  // namespace
}  // namespace pitch::testing
