// World loading end to end: the shipped worlds, extends, overrides, and each kind of bad input
// refused with FILE:LINE:COL: key.path: message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

const std::string kSource = PITCH_SOURCE_DIR;

/// The error message of loading `text`, or "" when it loads.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_world_text(text, "w.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(WorldLoader, DefaultWorldLoads) {
  const World w = load_world(kSource + "/worlds/msrs_field.yaml");
  EXPECT_EQ(w.name, "msrs_field");
  EXPECT_DOUBLE_EQ(w.sim.field.length, 4.0);
  EXPECT_DOUBLE_EQ(w.sim.field.width, 2.8);
  EXPECT_DOUBLE_EQ(w.sim.field.goal.width, 0.4);
  ASSERT_EQ(w.sim.teams[0].robots.size(), 1u);
  EXPECT_DOUBLE_EQ(w.sim.teams[0].robots[0].start.x, -1.0);
  EXPECT_EQ(w.kind, ExperimentKind::kNone);
}

TEST(WorldLoader, TextbookWorldsLoad) {
  const World windy = load_world(kSource + "/worlds/gridworld/windy.yaml");
  ASSERT_EQ(windy.kind, ExperimentKind::kGridworld);
  EXPECT_EQ(windy.gridworld.rows, 7);
  EXPECT_EQ(windy.gridworld.wind, (std::vector<int>{0, 0, 0, 1, 1, 1, 2, 2, 1, 0}));
  const World cliff = load_world(kSource + "/worlds/gridworld/cliff.yaml");
  ASSERT_EQ(cliff.gridworld.cliff.size(), 10u);
  EXPECT_EQ(cliff.gridworld.cliff.front().col, 1);
  EXPECT_EQ(cliff.gridworld.cliff.back().col, 10);
  EXPECT_EQ(cliff.gridworld.cliff.back().row, 3);
}

TEST(WorldLoader, TextbookWorldFilesAreTheBooksWorlds) {
  const auto same = [](const learning::GridworldSpec& a, const learning::GridworldSpec& b) {
    return a.rows == b.rows && a.cols == b.cols && a.start == b.start && a.goal == b.goal &&
           a.wind == b.wind && a.cliff == b.cliff && a.step_reward == b.step_reward &&
           a.cliff_reward == b.cliff_reward && a.cliff_returns_to_start == b.cliff_returns_to_start;
  };
  EXPECT_TRUE(same(load_world(kSource + "/worlds/gridworld/windy.yaml").gridworld,
                   learning::windy_gridworld_spec()));
  learning::GridworldSpec cliff = learning::cliff_walking_spec();
  learning::GridworldSpec loaded = load_world(kSource + "/worlds/gridworld/cliff.yaml").gridworld;
  if (loaded.wind.empty()) loaded.wind.assign(static_cast<std::size_t>(loaded.cols), 0);
  if (cliff.wind.empty()) cliff.wind.assign(static_cast<std::size_t>(cliff.cols), 0);
  EXPECT_TRUE(same(loaded, cliff));
}

TEST(WorldLoader, BallFindingWorldsLoad) {
  const World w = load_world(kSource + "/worlds/ball_finding_1602.yaml");
  ASSERT_EQ(w.kind, ExperimentKind::kBallFinding);
  EXPECT_EQ(w.name, "ball_finding_1602");
  EXPECT_EQ(w.ball_finding.grid.cols, 40);
  EXPECT_DOUBLE_EQ(w.sim.field.length, 4.0);  // from the base world
  EXPECT_FALSE(w.ball_finding.agent_random);
  EXPECT_DOUBLE_EQ(w.ball_finding.ball_position.x, 1.0);
  EXPECT_EQ(w.learning.epsilon.decay, learning::ScheduleDecay::Exponential);
  // The shaping term's discount is the learner's.
  EXPECT_DOUBLE_EQ(w.ball_finding.shaping_gamma, 0.99);
  EXPECT_DOUBLE_EQ(load_world(kSource + "/worlds/ball_finding_1602.yaml", {"learning.gamma=0.5"})
                       .ball_finding.shaping_gamma,
                   0.5);
  const World w402 =
      load_world(kSource + "/worlds/ball_finding_402.yaml",
                 {"experiment.agent.start=random", "experiment.ball.position=random"});
  EXPECT_EQ(w402.ball_finding.grid.rows, 20);
  EXPECT_TRUE(w402.ball_finding.agent_random);
  EXPECT_TRUE(w402.ball_finding.ball_random);
  try {
    load_world(kSource + "/worlds/ball_finding_402.yaml", {"experiment.ball.position=[3, 0]"});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("--set:1:26: experiment.ball.position: outside the field", 0),
        0u)
        << e.what();
  }
}

TEST(WorldLoader, ContentHashIsStableAndSensitive) {
  const auto path = kSource + "/worlds/msrs_field.yaml";
  const World a = load_world(path);
  const World b = load_world(path);
  EXPECT_EQ(a.content_hash, b.content_hash);
  const World c = load_world(path, {"ball.mass=0.05"});
  EXPECT_NE(a.content_hash, c.content_hash);
  EXPECT_DOUBLE_EQ(c.sim.ball.mass, 0.05);
}

TEST(WorldLoader, ExtendsMergesTheBaseRelativeToTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / "pitch_worlds_extends";
  std::filesystem::create_directories(dir / "sub");
  std::ofstream(dir / "base.yaml") << "name: base\nfield: {length: 3.0, width: 2.0}\n";
  std::ofstream(dir / "sub" / "child.yaml")
      << "extends: ../base.yaml\nname: child\nfield: {width: 1.5}\n";
  const World w = load_world((dir / "sub" / "child.yaml").string());
  EXPECT_EQ(w.name, "child");
  EXPECT_DOUBLE_EQ(w.sim.field.length, 3.0);
  EXPECT_DOUBLE_EQ(w.sim.field.width, 1.5);
  std::ofstream(dir / "loop.yaml") << "extends: loop.yaml\n";
  EXPECT_THROW(load_world((dir / "loop.yaml").string()), ConfigError);
  std::filesystem::remove_all(dir);
}

TEST(WorldLoader, OverridesParseValuesAsYaml) {
  const World w =
      load_world_text("name: t\n", "w.yaml",
                      {"teams.home.robots=[{start: [0.5, 0.5]}, {start: [-0.5, -0.5, 1.0]}]",
                       "learning.epsilon={start: 0.2, end: 0.01, episodes: 10}"});
  ASSERT_EQ(w.sim.teams[0].robots.size(), 2u);
  EXPECT_DOUBLE_EQ(w.sim.teams[0].robots[1].start.heading, 1.0);
  EXPECT_DOUBLE_EQ(w.learning.epsilon.start, 0.2);
  EXPECT_EQ(w.learning.epsilon.decay, learning::ScheduleDecay::Exponential);
}

TEST(WorldLoader, RobotEntriesOverrideDefaults) {
  const World w = load_world_text(
      "robot: {mass: 0.7}\nteams: {home: {robots: [{start: [0, 0.5], mass: 0.9}, {start: [0, "
      "-0.5]}]}}\n",
      "w.yaml");
  EXPECT_DOUBLE_EQ(w.sim.teams[0].robots[0].mass, 0.9);
  EXPECT_DOUBLE_EQ(w.sim.teams[0].robots[1].mass, 0.7);
}

struct BadCase {
  const char* name;
  const char* yaml;
  const char* expected;  // the whole one-line message
};

class BadWorld : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadWorld, IsRefusedWithWhereAndWhat) {
  EXPECT_EQ(error_of(GetParam().yaml), GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    EachKind, BadWorld,
    ::testing::Values(
        BadCase{"unknown_key", "field:\n  lenght: 4\n",
                "w.yaml:2:3: field.lenght: unknown key (did you mean 'length'?)"},
        BadCase{"unknown_section", "feild: {}\n",
                "w.yaml:1:1: feild: unknown key (did you mean 'field'?)"},
        BadCase{"duplicate", "seed: 1\nseed: 2\n",
                "w.yaml:2:1: seed: duplicate key (first defined at line 1)"},
        BadCase{"wrong_type", "field: {length: long}\n",
                "w.yaml:1:17: field.length: expected a number, got 'long'"},
        BadCase{"section_not_map", "ball: 3\n",
                "w.yaml:1:7: ball: expected a map of keys, got '3'"},
        BadCase{"negative_size", "field: {width: -2}\n",
                "w.yaml:1:16: field.width: must be in [0.2, 100], got -2"},
        BadCase{
            "goal_too_wide", "field: {width: 1.0, goal: {width: 1.2}}\n",
            "w.yaml:1:35: field.goal.width: goal wider than its wall (field.width is 1.000000)"},
        BadCase{"start_outside", "teams: {home: {robots: [{start: [2.5, 0]}]}}\n",
                "w.yaml:1:33: teams.home.robots.0.start: start pose outside the field (x must be "
                "within "
                "+-1.962500, y within +-1.362500)"},
        BadCase{"start_missing", "teams: {home: {robots: [{mass: 1}]}}\n",
                "w.yaml:1:25: teams.home.robots.0.start: required key is missing"},
        BadCase{"too_many_robots",
                "teams: {away: {robots: [{start: [0,0]},{start: [0,0.2]},{start: [0,0.4]},{start: "
                "[0,0.6]},"
                "{start: [0,0.8]},{start: [0,1.0]}]}}\n",
                "w.yaml:1:24: teams.away.robots: at most 5 robots per team, got 6"},
        BadCase{"overlap", "teams: {home: {robots: [{start: [0.5, 0]}, {start: [0.52, 0]}]}}\n",
                "w.yaml:1:52: teams.home.robots.1.start: overlaps teams.home.robots.0.start"},
        BadCase{"bad_pose", "teams: {home: {robots: [{start: [1]}]}}\n",
                "w.yaml:1:33: teams.home.robots.0.start: expected [x, y] or [x, y, heading]"},
        BadCase{"dribbler_force", "robot: {dribbler: {enabled: true, hold_force: -0.1}}\n",
                "w.yaml:1:47: robot.dribbler.hold_force: must be in [0, 100], got -0.1"},
        BadCase{"dribbler_key",
                "teams: {home: {robots: [{start: [0.5, 0], dribbler: {reech: 0.01}}]}}\n",
                "w.yaml:1:54: teams.home.robots.0.dribbler.reech: unknown key (did you mean "
                "'reach'?)"},
        BadCase{"bad_dt", "physics: {dt: 0}\n",
                "w.yaml:1:15: physics.dt: must be in (0, 0.1], got 0"},
        BadCase{"bad_alpha", "learning: {alpha: 1.5}\n",
                "w.yaml:1:19: learning.alpha: must be in (0, 1], got 1.5"},
        BadCase{"bad_algo", "learning: {algo: sarsaa}\n",
                "w.yaml:1:18: learning.algo: must be one of sarsa, q-learning, optimized-sarsa, "
                "td0, sarsa-lambda, got "
                "'sarsaa' (did you mean 'sarsa'?)"},
        BadCase{"bad_bool", "referee: {reset_on_goal: maybe}\n",
                "w.yaml:1:26: referee.reset_on_goal: expected true or false, got 'maybe'"},
        BadCase{"kind_missing", "experiment: {rows: 3}\n",
                "w.yaml:1:13: experiment.kind: required key is missing"},
        BadCase{"grid_goal_outside",
                "experiment: {kind: gridworld, rows: 3, cols: 4, start: [0, 0], goal: [3, 1]}\n",
                "w.yaml:1:71: experiment.goal.0: row 3 outside the grid (0..2)"},
        BadCase{"grid_wind_length",
                "experiment: {kind: gridworld, rows: 3, cols: 4, start: [0, 0], goal: [2, 1], "
                "wind: [1, 1]}\n",
                "w.yaml:1:84: experiment.wind: expected 4 entries (one per column), got 2"},
        BadCase{"grid_goal_on_cliff",
                "experiment: {kind: gridworld, rows: 3, cols: 4, start: [0, 0], goal: [2, 1], "
                "cliff: [[2, 1]]}\n",
                "w.yaml:1:85: experiment.cliff: the goal cell is a cliff cell"},
        BadCase{"yaml_syntax", "field: {length: [1, 2}\n",
                "w.yaml:1:22: YAML syntax error: illegal flow end"},
        BadCase{"not_a_map", "- 1\n- 2\n", "w.yaml:1:1: a world file must be a map of sections"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(WorldLoader, BadOverridesNameTheOverride) {
  EXPECT_EQ(error_of("name: t\n", {"field.length"}),
            "--set:1:1: expected key.path=value, got 'field.length'");
  EXPECT_EQ(error_of("name: t\n", {"seed=2", "field.lenght=3"}),
            "--set:2:1: field.lenght: unknown key (did you mean 'length'?)");
  EXPECT_EQ(error_of("name: t\n", {"learning.gamma=2"}),
            "--set:1:16: learning.gamma: must be in [0, 1], got 2");
}

TEST(WorldLoader, MissingFileIsAConfigError) {
  try {
    load_world("/nonexistent/world.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/world.yaml: cannot open file (no such file or directory)");
  }
}

TEST(WorldLoader, DescribeSummarisesTheWorld) {
  const World w = load_world(kSource + "/worlds/msrs_field.yaml");
  const std::string text = describe(w);
  EXPECT_NE(text.find("4.00 x 2.80 m"), std::string::npos);
  EXPECT_NE(text.find("team home  1 robot(s)"), std::string::npos);
}

}  // namespace
}  // namespace pitch::worlds
