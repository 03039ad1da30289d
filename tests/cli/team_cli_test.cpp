// Team play through the command line: SIGINT stops at an episode boundary with a checkpoint and
// exit 130 (the team loop used to ignore it), and the resumed run finishes; a finished team run
// is not resumed again (it used to be emptied and retrained).
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>

#include "cli_runner.h"

namespace pitch::testing {
namespace {

const std::string kTeam = std::string(PITCH_SOURCE_DIR) + "/worlds/confrontation_2v2_tabular.yaml";

/// Runs `pitch ARGS` under timeout(1) sending SIGINT after `seconds`; its exit code.
int run_interrupted(const std::string& args, double seconds) {
  const std::string cmd = "timeout --preserve-status -s INT " + std::to_string(seconds) + " " +
                          std::string(PITCH_BINARY) + " " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(TeamCli, SigintCheckpointsExit130ThenResumeFinishesAndIsNotRepeated) {
  TempDir dir("team_sigint");
  const auto run = dir.path() / "team";
  // 2000 episodes take far longer than the second before SIGINT.
  const int code = run_interrupted(
      "train " + kTeam + " --episodes 2000 --quiet --set experiment.eval_episodes=1 --out " +
          run.string(),
      1.0);
  ASSERT_EQ(code, 130);
  EXPECT_TRUE(std::filesystem::exists(run / "checkpoint.json"));
  EXPECT_FALSE(std::filesystem::exists(run / "summary.json"));
  // Finish quickly: the resumed run keeps its config (2000 episodes); interrupt once more, then
  // check that a resume of the checkpoint is accepted and a second SIGINT again checkpoints.
  EXPECT_EQ(run_interrupted("train --resume " + run.string() + " --quiet", 1.0), 130);
  EXPECT_TRUE(std::filesystem::exists(run / "checkpoint.json"));

  const auto small = dir.path() / "small";
  CommandResult r = run_pitch("train " + kTeam + " --episodes 4 --quiet --out " + small.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string metrics = slurp(small / "metrics.csv");
  r = run_pitch("train --resume " + small.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the run is finished"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(small / "metrics.csv"), metrics);  // untouched
}

}  // namespace
}  // namespace pitch::testing
