// Check files (worlds/check_loader.h): a valid file is read into checks and expectations, and
// every kind of bad input is one located error (file:line:column: key path: message).
#include <gtest/gtest.h>

#include <string>

#include "worlds/check_loader.h"

namespace pitch::worlds {
namespace {

const std::string kWorlds = std::string(PITCH_SOURCE_DIR) + "/worlds";

CheckFile load(const std::string& body) {
  return load_checks_text("checks:\n  - name: c\n    world: ball_finding_402.yaml\n" + body,
                          "c.yaml", kWorlds);
}

/// The error's text for a check file that must be refused.
std::string error_of(const std::string& body) {
  try {
    load(body);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(CheckLoader, ReadsChecksAndExpectations) {
  const CheckFile f = load(
      "    set: {training.episodes: 5}\n"
      "    seeds: {first: 3, count: 4}\n"
      "    expect:\n"
      "      - {figure: greedy_steps, at_most: optimal_steps, seeds: 3}\n"
      "      - {figure: successes, interval_low_at_least: 2.5, level: 0.9}\n"
      "      - {converged_by: 20}\n"
      "      - {golden_path: \"g/p_s{seed}.path\"}\n"
      "      - {golden_trajectory: g/t.trajectory, within: 0.05, seed: 4}\n"
      "      - {golden_table: g/q.table, max_differing: 2}\n"
      "      - {golden_table: g/q.table, max_visit_share: 0.05}\n");
  ASSERT_EQ(f.checks.size(), 1u);
  const Check& c = f.checks[0];
  EXPECT_EQ(c.name, "c");
  EXPECT_EQ(c.sweep.seeds, (std::vector<std::uint64_t>{3, 4, 5, 6}));
  ASSERT_EQ(c.sweep.set.size(), 1u);
  EXPECT_EQ(c.sweep.set[0].assignment, "training.episodes=5");
  ASSERT_EQ(c.expect.size(), 7u);
  EXPECT_EQ(c.expect[0].kind, ExpectKind::kFigure);
  EXPECT_EQ(c.expect[0].comparison, Comparison::kAtMost);
  EXPECT_EQ(c.expect[0].bound_figure, "optimal_steps");
  EXPECT_EQ(c.expect[0].across, AcrossSeeds::kAtLeast);
  EXPECT_EQ(c.expect[0].seeds_at_least, 3);
  EXPECT_EQ(c.expect[1].across, AcrossSeeds::kIntervalLow);
  EXPECT_DOUBLE_EQ(c.expect[1].bound, 2.5);
  EXPECT_DOUBLE_EQ(c.expect[1].level, 0.9);
  EXPECT_EQ(c.expect[2].kind, ExpectKind::kConverged);
  EXPECT_EQ(c.expect[2].episode, 20);
  EXPECT_EQ(c.expect[3].golden_seeds, c.sweep.seeds);
  EXPECT_EQ(golden_file_for(c.expect[3], 5), kWorlds + "/g/p_s5.path");
  EXPECT_EQ(c.expect[4].golden_seeds, (std::vector<std::uint64_t>{4}));
  EXPECT_DOUBLE_EQ(c.expect[4].within, 0.05);
  EXPECT_EQ(c.expect[5].golden_seeds, (std::vector<std::uint64_t>{3}));  // the first seed
  EXPECT_EQ(c.expect[5].max_differing, 2);
  EXPECT_DOUBLE_EQ(c.expect[5].max_visit_share, -1.0);  // not given
  EXPECT_DOUBLE_EQ(c.expect[6].max_visit_share, 0.05);
}

TEST(CheckLoader, RefusesBadInputAtItsLocation) {
  const std::string seeds = "    seeds: [1, 2]\n    expect:\n";
  EXPECT_EQ(error_of(seeds + "      - {figure: greedy_steps}\n"),
            "c.yaml:6:9: checks.0.expect.0: a figure needs one bound: at_least, at_most, equals, "
            "interval_low_at_least or interval_high_at_most");
  EXPECT_NE(error_of(seeds + "      - {figure: greedy_steps, at_most: 3, wihtin: 2}\n")
                .find("c.yaml:6:44: checks.0.expect.0.wihtin: unknown key"),
            std::string::npos);
  EXPECT_EQ(error_of(seeds + "      - {converged_by: 20, seeds: 3}\n"),
            "c.yaml:6:35: checks.0.expect.0.seeds: must be in [1, 2], got 3");
  EXPECT_NE(error_of(seeds + "      - {golden_path: p.path, seed: 7}\n")
                .find("c.yaml:6:37: checks.0.expect.0.seed: seed 7 is not one of the check's"),
            std::string::npos);
  EXPECT_NE(error_of(seeds + "      - {golden_trajectory: t.trajectory}\n")
                .find("checks.0.expect.0.within"),
            std::string::npos);
  EXPECT_NE(error_of(seeds + "      - {converged_by: 2, golden_path: p}\n")
                .find("an expectation names one of converged_by and golden_path, not both"),
            std::string::npos);
  EXPECT_NE(error_of("    seeds: [1]\n    expect:\n"
                     "      - {figure: successes, interval_low_at_least: 1}\n")
                .find("needs at least 2 seeds"),
            std::string::npos);
  EXPECT_EQ(
      error_of(seeds + "      - {golden_table: q.table, max_differing: 1, max_visit_share: 0}\n"),
      "c.yaml:6:68: checks.0.expect.0.max_visit_share: one bound per table expectation "
      "(max_differing and max_visit_share: write two expectations)");
  EXPECT_NE(error_of(seeds + "      - {golden_table: q.table, max_visit_share: 1.5}\n")
                .find("c.yaml:6:50: checks.0.expect.0.max_visit_share: must be in [0, 1], got 1.5"),
            std::string::npos);
  // A bad override fails at its line in the check file, like a sweep's.
  EXPECT_NE(error_of("    set: {learning.gamma: 2}\n" + seeds + "      - {converged_by: 2}\n")
                .find("c.yaml:4:27: learning.gamma"),
            std::string::npos);
  EXPECT_NE(error_of(seeds).find("checks.0.expect: expected a non-empty list"), std::string::npos);
  EXPECT_NE(error_of("    seeds: [1]\n    expect: [{converged_by: 2}]\n    name2: x\n")
                .find("checks.0.name2: unknown key"),
            std::string::npos);
}

TEST(CheckLoader, RefusesTwoChecksOfOneName) {
  try {
    load_checks_text(
        "checks:\n"
        "  - {name: a, world: ball_finding_402.yaml, seeds: [1], expect: [{converged_by: 2}]}\n"
        "  - {name: a, world: ball_finding_402.yaml, seeds: [1], expect: [{converged_by: 2}]}\n",
        "d.yaml", kWorlds);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "d.yaml:3:5: checks.1.name: check 'a' is named twice");
  }
}

}  // namespace
}  // namespace pitch::worlds
