// Hostile input to the world and sweep readers: every case is refused when the file is loaded,
// as one located ConfigError (FILE:LINE:COL: key.path: reason), before the work or allocation
// its limit bounds (docs/world_format.md, "Limits"). Nothing else may escape: no bad_alloc, no
// filesystem_error, no hang on a FIFO, no exponential alias expansion.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "worlds/sweep_loader.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

namespace fs = std::filesystem;

const std::string kSource = PITCH_SOURCE_DIR;

/// A fresh temporary directory, removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(fs::temp_directory_path() /
              ("pitch_hostile_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  /// Writes `text` to `name` in the directory; returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return (path_ / name).string();
  }

 private:
  fs::path path_;
};

/// The message of the ConfigError `f` throws; fails the test if it throws anything else or
/// nothing.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ConfigError: " << e.what();
    return "";
  }
  ADD_FAILURE() << "accepted";
  return "";
}

std::string text_error(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return error_of([&] { load_world_text(yaml, "w.yaml", overrides); });
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

// Issue 24: only team play spins a dribbler; elsewhere its keys are refused at their place.
TEST(HostileInput, DribblerKeysOutsideTeamPlayAreRefusedAtTheKey) {
  const std::string ball_finding =
      "experiment: {kind: ball_finding}\nteams: {home: {robots: [{start: [-0.5, 0]}]}}\n";
  EXPECT_EQ(text_error(ball_finding + "robot: {dribbler: {enabled: true}}\n"),
            "w.yaml:3:9: robot.dribbler: not used by kind 'ball_finding' (only kind "
            "'confrontation' and keepaway's experiment.pass 'dribbler' spin a dribbler)");
  EXPECT_EQ(text_error("experiment: {kind: ball_finding}\nteams: {home: {robots: [{start: [-0.5, "
                       "0], dribbler: {enabled: true}}]}}\n"),
            "w.yaml:2:44: teams.home.robots.0.dribbler: not used by kind 'ball_finding' (only "
            "kind 'confrontation' and keepaway's experiment.pass 'dribbler' spin a dribbler)");
  EXPECT_NO_THROW(load_world_text(
      "experiment: {kind: confrontation}\nrobot: {dribbler: {enabled: true}}\n", "w.yaml"));
  // Keepaway's dribbler pass holds the ball with robot.dribbler's limits; its walk-round pass
  // spins no dribbler.
  TempDir dir("keepaway_dribbler");
  const std::string base = "extends: " + kSource + "/worlds/keepaway_3v2_walkround.yaml\n";
  const std::string walk = dir.write("walk.yaml", base + "robot: {dribbler: {hold_force: 0.2}}\n");
  EXPECT_EQ(error_of([&] { load_world(walk); }),
            walk +
                ":2:9: robot.dribbler: not used by experiment.pass 'walk-round' (only the "
                "dribbler pass spins the keepers' dribblers)");
  const std::string pass = dir.write(
      "pass.yaml", base + "experiment: {pass: dribbler}\nrobot: {dribbler: {hold_force: 0.2}}\n");
  EXPECT_NO_THROW(load_world(pass));
  // The dribbler pass turns the keepers' dribblers on and the takers' off itself: a written
  // `enabled` would do nothing, so it is refused, in the robot section and per robot.
  const std::string on = dir.write(
      "on.yaml", base + "experiment: {pass: dribbler}\nrobot: {dribbler: {enabled: false}}\n");
  EXPECT_EQ(error_of([&] { load_world(on); }),
            on + ":3:20: robot.dribbler.enabled: not used by experiment.pass 'dribbler' (it turns "
                 "the keepers' dribblers on and the takers' off)");
  const std::string shipped = "extends: " + kSource + "/worlds/keepaway_3v2.yaml\n";
  const std::string each =
      dir.write("each.yaml", shipped +
                                 "teams: {away: {robots: [{start: [-0.6, 0.6], dribbler: {enabled: "
                                 "true}}, {start: [-0.5, 0.5]}]}}\n");
  EXPECT_EQ(error_of([&] { load_world(each); }),
            each +
                ":2:57: teams.away.robots.0.dribbler.enabled: not used by experiment.pass "
                "'dribbler' (it turns the keepers' dribblers on and the takers' off)");
}

/// Runs `f` and returns how long it took, in seconds.
template <class F>
double seconds(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// --- 1. non-regular files, the byte cap ------------------------------------------------------

TEST(HostileInput, NonRegularWorldFilesAreRefusedWithoutOpeningThem) {
  TempDir dir("nonregular");
  const std::string fifo = (dir.path() / "world.fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO with no writer would block for ever: the test finishing is the proof.
  EXPECT_EQ(error_of([&] { load_world(fifo); }), fifo + ": not a regular file (a FIFO)");
  EXPECT_EQ(error_of([&] { load_world(dir.path().string()); }),
            dir.path().string() + ": not a regular file (a directory)");
  EXPECT_EQ(error_of([&] { load_world("/dev/zero"); }),
            "/dev/zero: not a regular file (a character device)");
  EXPECT_EQ(error_of([&] { load_sweep(fifo); }), fifo + ": not a regular file (a FIFO)");
}

TEST(HostileInput, NonRegularExtendsTargetsAreRefusedAtTheExtendsKey) {
  TempDir dir("extends_nonregular");
  ASSERT_EQ(::mkfifo((dir.path() / "base.fifo").c_str(), 0600), 0);
  fs::create_directories(dir.path() / "base_dir");
  const std::string fifo = dir.write("a.yaml", "name: a\nextends: base.fifo\n");
  EXPECT_EQ(error_of([&] { load_world(fifo); }), fifo + ":2:10: extends: base world '" +
                                                     (dir.path() / "base.fifo").string() +
                                                     "': not a regular file (a FIFO)");
  const std::string folder = dir.write("b.yaml", "extends: base_dir\n");
  EXPECT_EQ(error_of([&] { load_world(folder); }), folder + ":1:10: extends: base world '" +
                                                       (dir.path() / "base_dir").string() +
                                                       "': not a regular file (a directory)");
  const std::string zero = dir.write("c.yaml", "extends: /dev/zero\n");
  EXPECT_EQ(error_of([&] { load_world(zero); }),
            zero +
                ":1:10: extends: base world '/dev/zero': not a regular file (a character "
                "device)");
  // A path too long for the file system is a located error too, not a filesystem_error.
  const std::string longname = dir.write("d.yaml", "extends: " + std::string(5000, 'x') + "\n");
  EXPECT_TRUE(starts_with(error_of([&] { load_world(longname); }), longname + ":1:10: extends: "));
}

TEST(HostileInput, NonRegularSweepWorldIsRefused) {
  TempDir dir("sweep_nonregular");
  ASSERT_EQ(::mkfifo((dir.path() / "w.fifo").c_str(), 0600), 0);
  const std::string sweep = dir.write("s.yaml", "world: w.fifo\nseeds: [1]\n");
  EXPECT_EQ(
      error_of([&] { load_sweep(sweep); }),
      sweep + ":1:8: world: " + (dir.path() / "w.fifo").string() + ": not a regular file (a FIFO)");
}

TEST(HostileInput, FilesOverOneMebibyteAreRefused) {
  TempDir dir("big");
  // Exactly at the limit: a comment filling 1 MiB, then nothing: an empty world.
  std::string at_limit = "#" + std::string(kMaxFileBytes - 2, 'x') + "\n";
  ASSERT_EQ(at_limit.size(), kMaxFileBytes);
  EXPECT_NO_THROW(load_world(dir.write("at.yaml", at_limit)));
  const std::string over = dir.write("over.yaml", at_limit + "\n");
  EXPECT_EQ(error_of([&] { load_world(over); }),
            over + ": larger than the limit of 1 MiB (1048577 bytes)");
  EXPECT_EQ(error_of([&] { load_sweep(over); }),
            over + ": larger than the limit of 1 MiB (1048577 bytes)");
  const std::string child = dir.write("child.yaml", "extends: over.yaml\n");
  EXPECT_EQ(error_of([&] { load_world(child); }),
            child + ":1:10: extends: base world '" + over +
                "': larger than the limit of 1 MiB (1048577 bytes)");
  EXPECT_TRUE(starts_with(text_error(at_limit + "\n"), "w.yaml: larger than the limit of 1 MiB"));
}

// --- 2. one document per file ---------------------------------------------------------------

TEST(HostileInput, ASecondDocumentIsRefusedAtItsLine) {
  EXPECT_EQ(text_error("name: a\n---\nname: b\n"),
            "w.yaml:2:1: a second YAML document ('---'): a file holds one document");
  EXPECT_EQ(text_error("name: a\nseed: 3\n...\n---\n"),
            "w.yaml:4:1: a second YAML document ('---'): a file holds one document");
  // One document, with its optional markers, is fine.
  EXPECT_EQ(load_world_text("---\nname: a\n...\n", "w.yaml").name, "a");
  TempDir dir("two_docs");
  const std::string f = dir.write("w.yaml", "seed: 2\n\n\n---\nseed: 3\n");
  EXPECT_EQ(error_of([&] { load_world(f); }),
            f + ":4:1: a second YAML document ('---'): a file holds one document");
  const std::string s = dir.write("s.yaml", "world: w.yaml\nseeds: [1]\n---\n");
  EXPECT_EQ(error_of([&] { load_sweep(s); }),
            s + ":3:1: a second YAML document ('---'): a file holds one document");
}

// --- 3. alias bombs and deep nesting ---------------------------------------------------------

TEST(HostileInput, AliasBombsAreRefusedQuickly) {
  // "Billion laughs": 10^9 scalars once expanded; refused as soon as the count passes the limit.
  const std::string bomb =
      "a: &a [x, x, x, x, x, x, x, x, x, x]\n"
      "b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
      "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\n"
      "d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
      "e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\n"
      "f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\n"
      "g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f, *f]\n"
      "h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g, *g]\n"
      "i: [*h, *h, *h, *h, *h, *h, *h, *h, *h, *h]\n";
  std::string message;
  EXPECT_LT(seconds([&] { message = text_error(bomb); }), 2.0);
  EXPECT_TRUE(starts_with(message, "w.yaml:5:")) << message;
  EXPECT_NE(message.find("more than 100000 nodes"), std::string::npos) << message;
  // Few nodes, much text: a 512 KiB scalar aliased 40 times is over the 16 MiB text limit.
  std::string aliases = "b: [*a";
  for (int i = 1; i < 40; ++i) aliases += ", *a";
  const std::string text_bomb = "a: &a " + std::string(512 << 10, 'x') + "\n" + aliases + "]\n";
  message = text_error(text_bomb);
  EXPECT_TRUE(starts_with(message, "w.yaml:2:")) << message;
  EXPECT_NE(message.find("MiB of text"), std::string::npos) << message;
  // Aliases within the limits are expanded as YAML says.
  const World w = load_world_text("learning: {alpha: &x 0.25}\nball: {restitution: *x}\n", "w");
  EXPECT_DOUBLE_EQ(w.learning.alpha.start, 0.25);
  EXPECT_DOUBLE_EQ(w.sim.ball.restitution, 0.25);
}

TEST(HostileInput, DeepNestingIsRefusedAtTheLevelPastTheLimit) {
  // Flow collections: the 65th nested '[' (column 3 + 65) is refused by the lexical pass.
  std::string deep = "a: ";
  for (int i = 0; i < 70; ++i) deep += "[";
  for (int i = 0; i < 70; ++i) deep += "]";
  EXPECT_EQ(text_error(deep + "\n"), "w.yaml:1:68: maps and lists nested deeper than 64 levels");
  // Block maps: the root (line 1) is level 1, so the map of line 65 is level 65.
  std::string block;
  for (int i = 0; i < 70; ++i) block += std::string(static_cast<std::size_t>(i), ' ') + "k:\n";
  const std::string message = text_error(block);
  EXPECT_TRUE(starts_with(message, "w.yaml:65:65: k.k.k.k.")) << message;
  EXPECT_NE(message.find("nested deeper than 64 levels"), std::string::npos) << message;
  // An unclosed 1 MiB of '[' (yaml-cpp alone would hold a gigabyte of tokens for it) is refused
  // by the lexical pass before yaml-cpp, at once.
  std::string unclosed;
  EXPECT_LT(seconds([&] { unclosed = text_error("a: " + std::string((1 << 20) - 10, '[')); }), 1.0);
  EXPECT_EQ(unclosed, "w.yaml:1:68: maps and lists nested deeper than 64 levels");
  // Brackets in quotes, comments, block scalars and plain text do not count: such a name
  // reaches the name rule (worlds/name_rule.h), which refuses the '[' itself, not the nesting.
  std::string brackets(70, '[');  // past the nesting limit, within a name's 128 bytes
  EXPECT_NO_THROW(load_world_text("name: w\n# " + brackets +
                                      "\nexperiment: {kind: gridworld, rows: 2, cols: 2, start: "
                                      "[0, 0], goal: [1, 1], rewards: {step: -1}} # " +
                                      brackets + "\n",
                                  "w.yaml"));
  const auto name_refusal = [&](const std::string& text) {
    const std::string m = text_error(text);
    EXPECT_NE(m.find("cannot name a world: it holds '['"), std::string::npos) << m;
    EXPECT_EQ(m.find("nested deeper"), std::string::npos) << m;
  };
  const std::string b60(60, '[');  // a name holds no line break: a folded block scalar
  name_refusal("name: \"" + brackets + "\"\n");
  name_refusal("name: >-\n  " + b60 + "\n  " + b60 + "\nseed: 3\n");
  name_refusal("name: a" + brackets + "\n");
  name_refusal("name: '" + brackets + "''s'\n");
  // An alias may not carry the nesting past the limit either.
  std::string anchored = "a: &a ";
  std::string nested = "b: ";
  for (int i = 0; i < 40; ++i) anchored += "[";
  for (int i = 0; i < 40; ++i) anchored += "]";
  for (int i = 0; i < 30; ++i) nested += "[";
  nested += "*a";
  for (int i = 0; i < 30; ++i) nested += "]";
  const std::string via_alias = text_error(anchored + "\n" + nested + "\n");
  EXPECT_TRUE(starts_with(via_alias, "w.yaml:2:34: b.0.")) << via_alias;
  EXPECT_NE(via_alias.find("deeper than 64 levels"), std::string::npos) << via_alias;
  // --set key paths too.
  std::string path = "a";
  for (int i = 0; i < 70; ++i) path += ".a";
  EXPECT_NE(text_error("name: t\n", {path + "=1"}).find("a key path deeper than 64 levels"),
            std::string::npos);
}

// --- 4. extends chains -----------------------------------------------------------------------

TEST(HostileInput, ExtendsChainsHaveAtMostEightFiles) {
  TempDir dir("chain");
  dir.write("w0.yaml", "name: w0\nseed: 5\n");
  for (int i = 1; i <= 8; ++i)
    dir.write("w" + std::to_string(i) + ".yaml",
              "extends: w" + std::to_string(i - 1) + ".yaml\nname: w" + std::to_string(i) + "\n");
  // w7 -> w6 -> ... -> w0: eight files.
  const World w = load_world((dir.path() / "w7.yaml").string());
  EXPECT_EQ(w.name, "w7");
  EXPECT_EQ(w.seed, 5u);
  // w8: nine files. Refused at the eighth file's extends, naming the chain.
  EXPECT_EQ(error_of([&] { load_world((dir.path() / "w8.yaml").string()); }),
            (dir.path() / "w1.yaml").string() +
                ":1:10: extends: an extends chain has at most 8 files: w8.yaml -> w7.yaml -> "
                "w6.yaml -> w5.yaml -> w4.yaml -> w3.yaml -> w2.yaml -> w1.yaml -> w0.yaml");
}

TEST(HostileInput, ExtendsCyclesAreRefusedAtTheExtendsKey) {
  TempDir dir("cycle");
  const std::string a = dir.write("a.yaml", "name: a\nextends: b.yaml\n");
  const std::string b = dir.write("b.yaml", "extends: ./a.yaml\n");
  EXPECT_EQ(error_of([&] { load_world(a); }),
            b + ":1:10: extends: circular extends chain: a.yaml -> b.yaml -> a.yaml");
  const std::string self = dir.write("self.yaml", "extends: self.yaml\n");
  EXPECT_EQ(error_of([&] { load_world(self); }),
            self + ":1:10: extends: circular extends chain: self.yaml -> self.yaml");
}

// --- 5. integer ranges -----------------------------------------------------------------------

TEST(HostileInput, SeedsOutsideZeroToTwoToTheSixtyThreeAreRefused) {
  EXPECT_EQ(text_error("seed: 18446744073709551616\n"),
            "w.yaml:1:7: seed: must be in [0, 9223372036854775807], got 18446744073709551616");
  EXPECT_EQ(text_error("seed: 9223372036854775808\n"),
            "w.yaml:1:7: seed: must be in [0, 9223372036854775807], got 9223372036854775808");
  EXPECT_EQ(text_error("seed: -1\n"),
            "w.yaml:1:7: seed: must be in [0, 9223372036854775807], got -1");
  EXPECT_EQ(load_world_text("seed: 9223372036854775807\n", "w").seed, 9223372036854775807u);
  EXPECT_EQ(text_error("name: t\n", {"seed=18446744073709551616"}),
            "--set:1:6: seed: must be in [0, 9223372036854775807], got 18446744073709551616");
  TempDir dir("seeds");
  dir.write("w.yaml", "name: w\n");
  const auto sweep = [&](const std::string& seeds) {
    return error_of([&] {
      load_sweep_text("world: w.yaml\nseeds: " + seeds + "\n", "s.yaml", dir.path().string());
    });
  };
  EXPECT_EQ(sweep("[1, 18446744073709551616]"),
            "s.yaml:2:12: seeds.1: must be in [0, 9223372036854775807], got "
            "18446744073709551616");
  EXPECT_EQ(sweep("[-3]"), "s.yaml:2:9: seeds.0: must be in [0, 9223372036854775807], got -3");
  EXPECT_EQ(sweep("{first: -1, count: 2}"),
            "s.yaml:2:16: seeds.first: must be in [0, 4611686018427387903], got -1");
}

TEST(HostileInput, ListIndicesPastTwoToTheSixtyFourAreOutOfRange) {
  // from_chars into size_t fails on 2^64 and used to leave index 0: robot 0 was overwritten.
  EXPECT_EQ(text_error("teams: {home: {robots: [{start: [0.5, 0]}]}}\n",
                       {"teams.home.robots.18446744073709551616.start=[0, 0]"}),
            "--set:1:1: teams.home.robots.18446744073709551616: index out of range (the list "
            "has 1 entries)");
  EXPECT_EQ(text_error("teams: {home: {robots: [{start: [0.5, 0]}]}}\n",
                       {"teams.home.robots.99999999999999999999999999=[]"}),
            "--set:1:1: teams.home.robots.99999999999999999999999999: index out of range (the "
            "list has 1 entries)");
}

TEST(HostileInput, EveryIntegerKeyRefusesOutOfRangeValuesWithTheMark) {
  EXPECT_EQ(text_error("training: {episodes: 99999999999999999999999}\n"),
            "w.yaml:1:22: training.episodes: must be in [1, 100000000], got "
            "99999999999999999999999");
  EXPECT_EQ(text_error("physics: {velocity_iterations: -9223372036854775809}\n"),
            "w.yaml:1:32: physics.velocity_iterations: must be in [1, 100], got "
            "-9223372036854775809");
  const std::string grid = "experiment: {kind: gridworld, rows: 4, cols: 12, start: [3, 0], ";
  // Cliff runs are integers (a double 1e300 cast to an integer was undefined behaviour).
  EXPECT_EQ(text_error(grid + "goal: [3, 11], cliff: [{row: 3, cols: [1, 1e300]}]}\n"),
            "w.yaml:1:107: experiment.cliff.0.cols.1: expected an integer, got '1e300'");
  EXPECT_EQ(text_error(grid + "goal: [3, 11], cliff: [{row: 3, cols: [1, 12]}]}\n"),
            "w.yaml:1:107: experiment.cliff.0.cols.1: must be in [0, 11], got 12");
  EXPECT_EQ(text_error(grid + "goal: [99999999999999999999, 11]}\n"),
            "w.yaml:1:72: experiment.goal.0: integer out of range (beyond 64 bits): "
            "'99999999999999999999'");
}

// --- 6. empty --set values, duplicate keys by full path --------------------------------------

TEST(HostileInput, AnEmptySetValueIsLocatedAfterTheEqualsSign) {
  EXPECT_EQ(text_error("name: t\n", {"field.length="}),
            "--set:1:14: field.length: expected a number, got nothing");
  EXPECT_EQ(text_error("name: t\n", {"seed=3", "training.episodes="}),
            "--set:2:19: training.episodes: expected an integer, got nothing");
}

TEST(HostileInput, DuplicateKeysAreNamedByTheirFullPath) {
  EXPECT_EQ(text_error("field:\n  length: 3\n  length: 4\n"),
            "w.yaml:3:3: field.length: duplicate key (first defined at line 2)");
  EXPECT_EQ(text_error("teams: {home: {robots: [{start: [0, 0], start: [1, 1]}]}}\n"),
            "w.yaml:1:41: teams.home.robots.0.start: duplicate key (first defined at line 1)");
  EXPECT_EQ(text_error("name: t\n", {"field={length: 3, length: 4}"}),
            "--set:1:19: field.length: duplicate key (first defined at line 1)");
}

// --- 7. flags blamed on the flag -------------------------------------------------------------

TEST(HostileInput, OverridesFromFlagsNameTheFlag) {
  TempDir dir("flags");
  const std::string windy = kSource + "/worlds/gridworld/windy.yaml";
  EXPECT_EQ(error_of([&] {
              load_world_labelled(windy, {Override::set("seed=2"),
                                          Override::flag("--episodes", "training.episodes=0")});
            }),
            "--episodes: training.episodes: must be in [1, 100000000], got 0");
  // --set overrides are numbered among themselves, whatever flags come first.
  EXPECT_EQ(error_of([&] {
              load_world_labelled(
                  windy, {Override::flag("--seed", "seed=4"), Override::set("field.lenght=3")});
            }),
            "--set:1:1: field.lenght: unknown key (did you mean 'length'?)");
  EXPECT_EQ(error_of([&] { load_world_labelled(windy, {Override::flag("--seed", "seed=-4")}); }),
            "--seed: seed: must be in [0, 9223372036854775807], got -4");
  EXPECT_TRUE(starts_with(
      error_of([&] { load_world_labelled(windy, {Override::flag("--algo", "learning.algo=[")}); }),
      "--algo: learning.algo: YAML syntax error"));
  // An error found after all sections are read (key use) still names the override that set it.
  const std::string team = kSource + "/worlds/confrontation_2v2.yaml";
  EXPECT_EQ(error_of([&] {
              load_world_labelled(team, {Override::flag("--algo", "learning.algo=td0"),
                                         Override::set("learning.entities=2")});
            }),
            "--set:1:1: learning.entities: not used by kind 'confrontation' (every learning robot "
            "is an actor of one match; there are no copies)");
  const World w = load_world_labelled(windy, {Override::flag("--episodes", "training.episodes=7"),
                                              Override::flag("--seed", "seed=9")});
  EXPECT_EQ(w.training.episodes, 7);
  EXPECT_EQ(w.seed, 9u);
}

// --- 8. checks made at load that used to fail at train time ---------------------------------

const char* kBallFinding =
    "teams: {home: {robots: [{start: [-1.0, -0.5, 0]}]}}\n"
    "experiment:\n"
    "  kind: ball_finding\n";

TEST(HostileInput, BallFindingAgentAndBallInTheSameAreaIsRefused) {
  EXPECT_EQ(text_error(std::string(kBallFinding) + "  grid: {cols: 20, rows: 20}\n"
                                                   "  agent: {start: [-1.0, -0.5, 0]}\n"
                                                   "  ball: {position: [-0.95, -0.45]}\n"),
            "w.yaml:6:20: experiment.ball.position: the agent and the ball start in the same area "
            "(cell [col 5, row 6] of the 20 x 20 grid): every episode would be over before it "
            "began");
  EXPECT_EQ(text_error(std::string(kBallFinding) + "  grid: {cols: 1, rows: 1}\n"),
            "w.yaml:4:9: experiment.grid: the agent and the ball start in the same area (cell "
            "[col 0, row 0] of the 1 x 1 grid): every episode would be over before it began");
  EXPECT_EQ(text_error(std::string(kBallFinding) +
                       "  grid: {cols: 1, rows: 1}\n  ball: {position: random}\n"),
            "w.yaml:5:20: experiment.ball.position: random: a 1 x 1 grid has no second area, and "
            "the agent and the ball must start in different areas");
}

TEST(HostileInput, BallFindingGridsWhoseTableCannotFitAreRefusedAtTheGrid) {
  EXPECT_EQ(text_error(std::string(kBallFinding) + "  grid: {cols: 1000, rows: 1000}\n"),
            "w.yaml:4:9: experiment.grid: a 1000 x 1000 grid has 1000004000004 states x 5 "
            "actions: its dense Q table needs 20000080000080 bytes (19073563 MiB), over "
            "learning.max_table_mb = 4096 MiB (use a smaller grid, a larger max_table_mb or "
            "table: sparse)");
  // A sparse table is not allocated at once, but the state index still has 32 bits.
  EXPECT_EQ(text_error(std::string(kBallFinding) +
                       "  grid: {cols: 1000, rows: 1000}\nlearning: {table: sparse}\n"),
            "w.yaml:4:9: experiment.grid: 1000 x 1000 cells + 2 goals = 1000002 areas, over the "
            "65535 areas of the 32-bit (agent area, ball area) state index (cols x rows <= "
            "65533)");
  EXPECT_EQ(text_error(std::string(kBallFinding) + "  grid: {cols: 1001, rows: 1}\n"),
            "w.yaml:4:16: experiment.grid.cols: must be in [1, 1000], got 1001");
  // The default 40 x 40 grid against a small limit: blamed on the limit.
  EXPECT_EQ(text_error(std::string(kBallFinding) + "learning: {max_table_mb: 1}\n"),
            "w.yaml:4:26: learning.max_table_mb: a 40 x 40 grid has 2566404 states x 5 actions: "
            "its dense Q table needs 51328080 bytes (49 MiB), over learning.max_table_mb = 1 MiB "
            "(use a smaller grid, a larger max_table_mb or table: sparse)");
  EXPECT_NO_THROW(load_world_text(
      std::string(kBallFinding) + "  grid: {cols: 200, rows: 200}\nlearning: {table: sparse}\n",
      "w.yaml"));
}

TEST(HostileInput, TrainingAndGridworldLimits) {
  EXPECT_EQ(text_error("training: {episodes: 100000001}\n"),
            "w.yaml:1:22: training.episodes: must be in [1, 100000000], got 100000001");
  const std::string grid = "experiment: {kind: gridworld, rows: 3, cols: 2, start: [0, 0], ";
  // learning::validate refuses a negative wind at train time: now at load.
  EXPECT_EQ(text_error(grid + "goal: [2, 1], wind: [0, -1]}\n"),
            "w.yaml:1:88: experiment.wind.1: must be in [0, 3], got -1");
  EXPECT_EQ(text_error(grid + "goal: [2, 1], cliff: [[1, 1], {row: 1, cols: [0, 1]}]}\n"),
            "w.yaml:1:94: experiment.cliff.1: cell [1, 1] is already a cliff cell");
  EXPECT_EQ(text_error("experiment: {kind: gridworld, rows: 4096, cols: 4096, start: [0, 0], "
                       "goal: [1, 1]}\nlearning: {max_table_mb: 100}\n"),
            "w.yaml:1:37: experiment.rows: a 4096 x 4096 gridworld has 16777216 states x 4 "
            "actions: its dense Q table needs 268435456 bytes (256 MiB), over "
            "learning.max_table_mb = 100 MiB (use a smaller grid, a larger max_table_mb or "
            "table: sparse)");
}

TEST(HostileInput, LearnerValuesTheTrainerWouldRefuseAreRefusedAtLoad) {
  // Tables are float32: 1e39 would start them at infinity (learning::validate, at train time).
  EXPECT_EQ(text_error("learning: {initial_q: 1e39}\n"),
            "w.yaml:1:23: learning.initial_q: must be in [-3e+38, 3e+38], got 1e39");
  EXPECT_EQ(text_error("learning: {initial_q: 1e400}\n"),
            "w.yaml:1:23: learning.initial_q: must be a finite number, got '1e400'");
}

TEST(HostileInput, SweepsOfTooManyJobsAreRefusedBeforeEnumeration) {
  TempDir dir("jobs");
  dir.write("w.yaml", "name: w\n");
  std::string values = "[";
  for (int i = 1; i <= 100; ++i) values += (i > 1 ? ", " : "") + std::to_string(i);
  values += "]";
  // 100^5 x 10^8 seeds = 10^18 configurations x seeds; enumerating them would never end.
  std::string sweep = "world: w.yaml\nseeds: {first: 1, count: 100000}\nvary:\n";
  for (const char* k : {"a", "b", "c", "d", "e"})
    sweep += std::string("  ") + k + ": {key: training.episodes, values: " + values + "}\n";
  std::string message;
  EXPECT_LT(seconds([&] {
              message = error_of([&] { load_sweep_text(sweep, "s.yaml", dir.path().string()); });
            }),
            2.0);
  EXPECT_EQ(message,
            "s.yaml:4:3: vary: 100 x 100 x 100 x 100 x 100 x 100000 seeds = 1000000000000000 "
            "jobs, over the limit of 100000 jobs");
  // Enough factors to overflow 64 bits.
  std::string overflow = "world: w.yaml\nseeds: [1]\nvary:\n";
  for (int f = 0; f < 10; ++f)
    overflow += "  f" + std::to_string(f) + ": {key: training.episodes, values: " + values + "}\n";
  EXPECT_EQ(error_of([&] { load_sweep_text(overflow, "s.yaml", dir.path().string()); }),
            "s.yaml:4:3: vary: 100 x 100 x 100 x 100 x 100 x 100 x 100 x 100 x 100 x 100 x 1 "
            "seeds = more than 2^64 - 2 jobs, over the limit of 100000 jobs");
  // The quick variant's seeds count too.
  EXPECT_EQ(error_of([&] {
              load_sweep_text(
                  "world: w.yaml\nseeds: [1]\nvary:\n  a: {key: training.episodes, "
                  "values: " +
                      values + "}\nquick: {seeds: {first: 1, count: 1001}}\n",
                  "s.yaml", dir.path().string());
            }),
            "s.yaml:5:8: quick.seeds: 100 x 1001 seeds = 100100 jobs, over the limit of 100000 "
            "jobs");
}

// --- 9. nothing but a located ConfigError ----------------------------------------------------

TEST(HostileInput, HugeKeysAndValuesGiveShortMessages) {
  // An explicit key ('? ') may be longer than the 1024 characters of a plain one.
  const std::string key(512 << 10, 'k');
  const std::string message = text_error("? " + key + "\n: 1\n");
  EXPECT_TRUE(starts_with(message, "w.yaml:1:3: kkkk")) << message.substr(0, 80);
  EXPECT_NE(message.find("...: unknown key"), std::string::npos) << message.substr(0, 300);
  EXPECT_LT(message.size(), 2000u);
  const std::string value = text_error("field: {length: " + std::string(512 << 10, '7') + "}\n");
  EXPECT_LT(value.size(), 2000u);
  EXPECT_TRUE(starts_with(value, "w.yaml:1:17: field.length: ")) << value.substr(0, 80);
}

TEST(HostileInput, ShootBucketListsAreBounded) {
  std::string edges = "[";
  for (int i = 1; i <= 65; ++i) edges += (i > 1 ? ", " : "") + std::to_string(i);
  edges += "]";
  EXPECT_EQ(text_error("experiment: {kind: shoot, buckets: {angle_deg: " + edges + "}}\n"),
            "w.yaml:1:48: experiment.buckets.angle_deg: at most 64 edges, got 65");
}

TEST(HostileInput, SweepValuesReachTheWorldUnchanged) {
  // Sweep values travel as flow YAML text: strings with commas or colons must not be folded or
  // split on the way, and a line break arrives too (a name holding one is then refused).
  TempDir dir("flow");
  dir.write("w.yaml", "name: w\n");
  EXPECT_THROW(load_sweep_text("world: w.yaml\nseeds: [1]\nvary:\n  n:\n    values:\n"
                               "      a: {name: \"x\\ny\"}\n",
                               "s.yaml", dir.path().string()),
               ConfigError);
  // Each value arrives whole: the name rule (worlds/name_rule.h) then refuses its space or
  // comma, quoting the value entire at its line of the sweep file.
  for (const std::string value : {"x y", "p, q: r"}) {
    try {
      (void)load_sweep_text(
          "world: w.yaml\nseeds: [1]\nvary:\n  n:\n    values:\n      a: {name: \"" + value +
              "\"}\n",
          "s.yaml", dir.path().string());
      ADD_FAILURE() << "a name '" << value << "' was accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + value + "' cannot name a world"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(flow_yaml(parse_yaml("[a b, 'c', {d: e f}]", "t")), "[\"a b\", \"c\", {d: \"e f\"}]");
}

TEST(HostileInput, RecursiveAliasesAreRefused) {
  const std::string message = text_error("a: &a [1, *a]\n");
  EXPECT_TRUE(starts_with(message, "w.yaml:1:")) << message;
}

}  // namespace
}  // namespace pitch::worlds
