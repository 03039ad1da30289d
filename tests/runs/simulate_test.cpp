// runs::simulate_world in-process: the files and figures it writes, determinism per seed, the
// seeded physics noise (off by default: the old hashes), the refusal of a seed that decides
// nothing, and the validation of the noise keys.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "tools/runs/errors.h"
#include "tools/runs/simulate.h"
#include "worlds/config_error.h"
#include "worlds/world_loader.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;

const std::string kSource = PITCH_SOURCE_DIR;
const std::string kField = kSource + "/worlds/msrs_field.yaml";
const std::string kTwoVsTwo = kSource + "/worlds/confrontation_2v2.yaml";

/// A fresh directory under the temp dir for one test, removed at the end.
class Scratch {
 public:
  Scratch() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("pitch_runs_" + std::string(info->test_suite_name()) +
                                         "_" + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~Scratch() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

worlds::World world(const std::string& path, std::vector<std::string> overrides = {}) {
  return worlds::load_world(path, overrides);
}

SimulateOptions options(const fs::path& out, const std::string& drive = "chase",
                        double seconds = 3.0) {
  SimulateOptions o;
  o.out = out;
  o.drive = drive;
  o.seconds = seconds;
  o.command = "simulate_test";
  return o;
}

std::string hex(std::uint64_t h) {
  std::ostringstream s;
  s << std::hex << h;
  return s.str();
}

// With the noise off (the default) the hashes of `pitch simulate` before the noise existed:
// `pitch simulate WORLD --drive D --seconds 10` at commit 566678a.
TEST(Simulate, NoiseOffGivesTheOldHashes) {
  Scratch dir;
  struct Case {
    std::string world, drive;
    std::uint64_t hash;
  };
  for (const Case& c : std::vector<Case>{{kField, "chase", 0xa13cdb411925c7d7ULL},
                                         {kField, "idle", 0xe9660c74cbf5963eULL},
                                         {kField, "random", 0x1066065a5b43192bULL},
                                         {kTwoVsTwo, "chase", 0x60b88e68953ccf60ULL},
                                         {kTwoVsTwo, "random", 0xe686d277fce0411cULL}}) {
    SCOPED_TRACE(c.world + " " + c.drive);
    for (const char* zero : {"", "noise={kickoff_jitter: 0, wheel_jitter: 0}"}) {
      std::vector<std::string> overrides;
      if (*zero) overrides.push_back(zero);
      const SimulateResult r =
          simulate_world(world(c.world, overrides), options(dir / "run", c.drive, 10.0));
      EXPECT_EQ(r.final_hash, c.hash) << "got " << hex(r.final_hash);
      EXPECT_EQ(r.physics_steps, 600);
    }
  }
}

TEST(Simulate, WritesTheRunDirectoryAndReturnsItsFigures) {
  Scratch dir;
  std::vector<std::pair<std::int64_t, std::int64_t>> reports;
  SimulateOptions o = options(dir / "run", "chase", 10.0);
  o.every = 7;
  o.progress = [&](std::int64_t done, std::int64_t total) { reports.emplace_back(done, total); };
  const SimulateResult r = simulate_world(world(kField), o);
  EXPECT_EQ(r.dir, dir / "run");
  EXPECT_EQ(r.snapshots, dir / "run" / "snapshots.csv");
  for (const char* f : {"config.yaml", "manifest.json", "snapshots.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(dir / "run" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "run" / "snapshots.csv.tmp"));
  EXPECT_EQ(r.seed, 1u);
  EXPECT_FALSE(r.random);
  EXPECT_EQ(r.goals[0], 2);  // the chaser scores twice in 10 s (as before the move)
  EXPECT_EQ(r.goals[1], 0);
  EXPECT_EQ(r.faults, 0);
  EXPECT_EQ(r.snapshots_written, 600 / 7 + 1);  // every 7th and the last
  const std::string csv = slurp(r.snapshots);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + r.snapshots_written);
  const std::string summary = slurp(dir / "run" / "summary.json");
  EXPECT_NE(summary.find("\"final_hash\": \"" + hex(r.final_hash)), std::string::npos) << summary;
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.back(), std::make_pair(std::int64_t{600}, std::int64_t{600}));
  for (const auto& [done, total] : reports) EXPECT_LE(done, total);
}

// Noise on: the same seed gives a byte-identical snapshot file and hash, another seed differs.
TEST(Simulate, NoiseSameSeedIdenticalOtherSeedDiffers) {
  Scratch dir;
  for (const std::string noise : {"noise.wheel_jitter=0.1", "noise.kickoff_jitter=0.05"}) {
    for (const std::string drive : {"chase", "idle"}) {
      if (drive == "idle" && noise == "noise.wheel_jitter=0.1") continue;  // 0 +- w: it moves
      SCOPED_TRACE(noise + " " + drive);
      const auto run = [&](int seed, const std::string& name) {
        SimulateOptions o = options(dir / name, drive);
        o.seed_requested = true;
        const SimulateResult r =
            simulate_world(world(kField, {noise, "seed=" + std::to_string(seed)}), o);
        EXPECT_TRUE(r.random);
        EXPECT_EQ(r.seed, static_cast<std::uint64_t>(seed));
        return std::make_pair(r.final_hash, slurp(r.snapshots));
      };
      const auto a = run(5, "a"), b = run(5, "b"), c = run(6, "c");
      EXPECT_EQ(a.first, b.first);
      EXPECT_EQ(a.second, b.second);
      EXPECT_FALSE(a.second.empty());
      EXPECT_NE(a.first, c.first);
      EXPECT_NE(a.second, c.second);
    }
  }
}

TEST(Simulate, WheelNoiseChangesAnIdleRunToo) {
  Scratch dir;
  const SimulateResult still = simulate_world(world(kField), options(dir / "a", "idle"));
  const SimulateResult shaken =
      simulate_world(world(kField, {"noise.wheel_jitter=0.2"}), options(dir / "b", "idle"));
  EXPECT_NE(still.final_hash, shaken.final_hash);
}

// A seed asked for where nothing is random is refused before anything is written.
TEST(Simulate, SeedWithoutRandomnessIsRefused) {
  Scratch dir;
  for (const std::string drive : {"chase", "idle"}) {
    SCOPED_TRACE(drive);
    SimulateOptions o = options(dir / ("refused-" + drive), drive);
    o.seed_requested = true;
    const worlds::World w = world(kField, {"seed=5"});
    EXPECT_FALSE(simulate_is_random(w, drive));
    try {
      simulate_world(w, o);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("no randomness"), std::string::npos) << what;
      EXPECT_NE(what.find("noise.wheel_jitter"), std::string::npos) << what;
      EXPECT_NE(what.find("noise.kickoff_jitter"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_EQ(what, seed_without_randomness(w, drive));
    }
    EXPECT_FALSE(fs::exists(o.out));
  }
  // Not refused: the random driver, or any noise; and a seed nobody asked for.
  for (const auto& [drive, noise] :
       std::vector<std::pair<std::string, std::string>>{{"random", "noise.wheel_jitter=0"},
                                                        {"chase", "noise.wheel_jitter=0.01"},
                                                        {"idle", "noise.kickoff_jitter=0.01"}}) {
    SCOPED_TRACE(drive + " " + noise);
    SimulateOptions o = options(dir / "ok", drive, 0.5);
    o.seed_requested = true;
    EXPECT_NO_THROW(simulate_world(world(kField, {noise, "seed=5"}), o));
    EXPECT_EQ(seed_without_randomness(world(kField, {noise}), drive), "");
  }
  EXPECT_NO_THROW(simulate_world(world(kField, {"seed=5"}), options(dir / "ok", "chase", 0.5)));
}

TEST(Simulate, BadOptionsAreInputErrorsBeforeAnythingIsWritten) {
  Scratch dir;
  const worlds::World w = world(kField);
  const auto refused = [&](SimulateOptions o, const std::string& needle) {
    SCOPED_TRACE(needle);
    o.out = dir / "bad";
    try {
      simulate_world(w, o);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "bad"));
  };
  SimulateOptions o;
  o.drive = "fast";
  refused(o, "unknown drive 'fast'");
  o = {};
  o.format = "xml";
  refused(o, "unknown format 'xml'");
  o = {};
  o.every = 0;
  refused(o, "every must be at least 1");
  o = {};
  o.seconds = 0.0;
  refused(o, "seconds must be a positive number");
  o = {};
  o.seconds = std::numeric_limits<double>::quiet_NaN();
  refused(o, "seconds must be a positive number");
  o = {};
  o.seconds = 1e12;
  refused(o, "more than the 1e9 allowed");
  // A directory of someone else's files is not emptied.
  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "notes.txt") << "keep me";
  EXPECT_THROW(simulate_world(w, options(dir / "mine")), InputError);
  EXPECT_EQ(slurp(dir / "mine" / "notes.txt"), "keep me");
}

/// The one-line ConfigError that loading kField with `overrides` gives.
std::string config_error(const std::vector<std::string>& overrides,
                         const std::string& path = kField) {
  try {
    worlds::load_world(path, overrides);
  } catch (const worlds::ConfigError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(NoiseKeys, BadValuesAreLocatedErrors) {
  EXPECT_EQ(config_error({"noise.wheel_jitter=-1"}),
            "--set:1:20: noise.wheel_jitter: must be in [0, 10], got -1");
  EXPECT_EQ(config_error({"seed=3", "noise.kickoff_jitter=-0.01"}),
            "--set:2:22: noise.kickoff_jitter: must be in [0, 0.5], got -0.01");
  for (const char* bad :
       {"noise.wheel_jitter=.nan", "noise.wheel_jitter=.inf", "noise.kickoff_jitter=.nan",
        "noise.wheel_jitter=fast", "noise.wheel_jitter=[1]"}) {
    SCOPED_TRACE(bad);
    const std::string e = config_error({bad});
    const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
    EXPECT_EQ(e.rfind("--set:1:", 0), 0u) << e;
    EXPECT_NE(e.find(": " + key + ": "), std::string::npos) << e;
  }
  EXPECT_NE(config_error({"noise.wheel_jiter=0.1"}).find("did you mean 'wheel_jitter'"),
            std::string::npos);
  EXPECT_NE(config_error({"noise=3"}).find("noise"), std::string::npos);
}

TEST(NoiseKeys, InAFileTheErrorNamesFileLineAndColumn) {
  Scratch dir;
  const fs::path file = dir / "w.yaml";
  std::ofstream(file) << "extends: " << kField << "\nnoise:\n  wheel_jitter: .nan\n";
  const std::string e = config_error({}, file.string());
  EXPECT_EQ(e.rfind(file.string() + ":3:17: noise.wheel_jitter: ", 0), 0u) << e;
}

// A jitter that could put a body off the field or onto another is refused, naming the limit.
TEST(NoiseKeys, KickoffJitterMustKeepBodiesApart) {
  // msrs_field: the robot starts 1 m behind the ball; the field is 2.8 m wide.
  EXPECT_EQ(config_error({"noise.kickoff_jitter=0.3"}), "(loaded)");
  const std::string e = config_error({"noise.kickoff_jitter=0.5"});
  EXPECT_EQ(e.rfind("--set:1:22: noise.kickoff_jitter: too large for these start positions: ", 0),
            0u)
      << e;
  EXPECT_NE(e.find("at most"), std::string::npos) << e;
  const std::string close =
      config_error({"teams.home.robots.0.start=[-0.1, 0, 0]", "noise.kickoff_jitter=0.05"});
  EXPECT_NE(close.find("teams.home.robots.0 could touch the ball"), std::string::npos) << close;
}

}  // namespace
}  // namespace pitch::runs
