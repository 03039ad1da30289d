// runs::run_sweeps_locally (the pool of `pitch check`): several sweeps' jobs on one pool give
// the same run files as each sweep alone through run_sweep, every index is written, and a
// directory that holds a sweep already is refused before anything is trained.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tools/runs/errors.h"
#include "tools/runs/sweep_run.h"
#include "worlds/sweep_loader.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

worlds::Sweep sweep(const std::string& name, const std::string& seeds) {
  return worlds::load_sweep_text("name: " + name +
                                     "\nworld: gridworld/cliff.yaml\n"
                                     "set: {training.episodes: 15}\nseeds: " +
                                     seeds + "\n",
                                 name + ".yaml", std::string(PITCH_SOURCE_DIR) + "/worlds");
}

TEST(SweepsLocally, OnePoolGivesTheRunsOfEachSweepAlone) {
  const fs::path dir = fs::path(::testing::TempDir()) / "pitch_sweeps_locally";
  fs::remove_all(dir);
  const std::vector<worlds::Sweep> sweeps = {sweep("a", "[1, 2, 3]"), sweep("b", "[4]")};
  std::vector<SweepOptions> options(2);
  for (int i = 0; i < 2; ++i) options[i].out = dir / "pool" / sweeps[i].name;
  const std::vector<SweepOutcome> out = run_sweeps_locally(sweeps, options, 2);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].total, 3);
  EXPECT_EQ(out[0].ran, 3);
  EXPECT_EQ(out[0].failed, 0);
  EXPECT_EQ(out[1].total, 1);
  EXPECT_EQ(out[1].failed, 0);
  for (int i = 0; i < 2; ++i) {
    SweepOptions alone;
    alone.out = dir / "alone" / sweeps[i].name;
    alone.jobs = 1;
    EXPECT_EQ(run_sweep(sweeps[i], alone).failed, 0);
    for (const SweepJob& job : plan_jobs(sweeps[i])) {
      const std::string a = slurp(options[i].out / "runs" / job.id / "metrics.csv");
      EXPECT_FALSE(a.empty());
      EXPECT_EQ(a, slurp(alone.out / "runs" / job.id / "metrics.csv")) << job.id;
    }
    // Every job indexed as done (the index's wall-clock columns differ between the two).
    const std::string index = slurp(options[i].out / "index.csv");
    for (const SweepJob& job : plan_jobs(sweeps[i]))
      EXPECT_NE(index.find("\n" + job.id + ",default," + std::to_string(job.seed) + ",done,"),
                std::string::npos)
          << index;
  }
  // The seeds' runs differ.
  EXPECT_NE(slurp(options[0].out / "runs/default_s1/metrics.csv"),
            slurp(options[0].out / "runs/default_s2/metrics.csv"));
  // A directory holding a sweep is refused before anything runs.
  EXPECT_THROW(run_sweeps_locally(sweeps, options, 2), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pitch::runs
