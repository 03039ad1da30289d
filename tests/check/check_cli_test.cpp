// `pitch check` through the binary: bad input (a missing or bad check file, a bad --jobs, a
// JUnit file in a missing directory, an --out that is the user's) is exit 2 with nothing
// written. What checks and diffs find is tested in process (check_goldens_test.cpp).
#include <gtest/gtest.h>

#include <fstream>

#include "tests/check/check_test_files.h"
#include "tests/cli/cli_runner.h"

namespace pitch::testing {
namespace {

namespace fs = std::filesystem;

const std::string& kWorld = kCheckWorld;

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

}  // namespace
}  // namespace pitch::testing
