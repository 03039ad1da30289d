// `pitch simulate` as a user meets it: exit codes and messages of the seed and noise options.
// The engine itself is tested in-process in tests/runs/simulate_test.cpp.
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.h"

namespace pitch::testing {
namespace {

const std::string kField = std::string(PITCH_SOURCE_DIR) + "/worlds/msrs_field.yaml";

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

TEST(SimulateCli, SeedWithoutRandomnessExitsTwoNamingTheNoiseKeys) {
  TempDir dir("sim_cli_refuse");
  for (const char* drive : {"chase", "idle"}) {
    SCOPED_TRACE(drive);
    const auto out = dir.path() / drive;
    const CommandResult r = run_pitch("simulate " + kField + " --seconds 1 --quiet --drive " +
                                      drive + " --seed 5 --out " + out.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("pitch: simulate --seed: this run has no randomness", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("noise.wheel_jitter"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(SimulateCli, SeedWithNoiseOrRandomDriverDecides) {
  TempDir dir("sim_cli_seed");
  const auto hash = [&](const std::string& args, const std::string& name) {
    const CommandResult r = run_pitch("simulate " + kField + " --seconds 2 --quiet " + args +
                                      " --out " + (dir.path() / name).string());
    EXPECT_EQ(r.exit_code, 0) << args << ": " << r.err;
    EXPECT_EQ(r.out.size(), 17u) << r.out;  // 16 hex digits and a newline
    return r.out;
  };
  for (const std::string args :
       {"--set noise.wheel_jitter=0.05", "--set noise.kickoff_jitter=0.02 --drive idle",
        "--drive random"}) {
    SCOPED_TRACE(args);
    const std::string a = hash(args + " --seed 5", "a");
    EXPECT_EQ(a, hash(args + " --seed 5", "b"));
    EXPECT_EQ(slurp(dir.path() / "a" / "snapshots.csv"), slurp(dir.path() / "b" / "snapshots.csv"));
    EXPECT_NE(a, hash(args + " --seed 6", "c"));
  }
  // No --seed: a deterministic run is fine, and the same each time.
  EXPECT_EQ(hash("--drive chase", "d"), hash("--drive chase", "e"));
}

TEST(SimulateCli, BadNoiseKeysExitTwoWithTheLocation) {
  const CommandResult neg =
      run_pitch("simulate " + kField + " --quiet --set noise.wheel_jitter=-0.1");
  EXPECT_EQ(neg.exit_code, 2);
  EXPECT_EQ(neg.err, "--set:1:20: noise.wheel_jitter: must be in [0, 10], got -0.1\n");
  const CommandResult nan =
      run_pitch("simulate " + kField + " --quiet --set noise.kickoff_jitter=.nan");
  EXPECT_EQ(nan.exit_code, 2);
  EXPECT_EQ(lines(nan.err), 1) << nan.err;
  EXPECT_EQ(nan.err.rfind("--set:1:22: noise.kickoff_jitter: ", 0), 0u) << nan.err;
}

}  // namespace
}  // namespace pitch::testing
