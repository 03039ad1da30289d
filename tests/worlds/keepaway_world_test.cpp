// The keepaway world file: it loads into the KeepawayDef and learner the run uses, its kick-off
// poses are agents::keepaway_kickoff's layout, and each key that does not fit is refused with
// FILE:LINE:COL: key.path: message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "agents/keepaway.h"
#include "worlds/config_error.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

const std::string kWorld = std::string(PITCH_SOURCE_DIR) + "/worlds/keepaway_3v2.yaml";

std::string error_of(const std::vector<std::string>& overrides) {
  try {
    load_world(kWorld, overrides);
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    const std::size_t at = m.find("keepaway_3v2.yaml");
    return at == std::string::npos ? m : m.substr(at);
  }
  return "";
}

TEST(KeepawayWorld, LoadsTheStudysTask) {
  const World w = load_world(kWorld);
  ASSERT_EQ(w.kind, ExperimentKind::kKeepaway);
  EXPECT_EQ(w.keepaway.keepers, 3);
  EXPECT_EQ(w.keepaway.takers, 2);
  EXPECT_EQ(w.keepaway.region, 1.6);
  EXPECT_EQ(w.keepaway.tiles.tilings, 32);
  EXPECT_NEAR(w.keepaway.tiles.angle, 10 * M_PI / 180, 1e-12);
  EXPECT_EQ(w.learning.algo, learning::Algorithm::SarsaLambda);
  // The study's LinearSarsaAgent and players.
  EXPECT_EQ(w.learning.lambda, 0.0);
  EXPECT_EQ(w.learning.initial_q, 0.0f);
  EXPECT_EQ(w.learning.epsilon.start, 0.01);
  EXPECT_EQ(w.learning.alpha.start, 0.125);
  EXPECT_EQ(w.keepaway.keeper_speed, w.keepaway.taker_speed);
  EXPECT_TRUE(w.keepaway.per_keeper);
  EXPECT_TRUE(w.keepaway.clear_unchosen_traces);
  EXPECT_EQ(w.keepaway.start, agents::KeepawayStart::kRandom);
  EXPECT_GT(w.keepaway.actuator_noise, 0.0);
  EXPECT_GT(w.keepaway.kick_noise, 0.0);
  // The study's keepers kick at once: the shipped pass is the dribbler pass; the walk-round pass
  // is the named variant, otherwise the same world.
  EXPECT_EQ(w.keepaway.pass, agents::KeepawayPassStyle::kDribbler);
  EXPECT_EQ(w.keepaway.hand_hold_distance, w.keepaway.region / 2);
  const World walk =
      load_world(std::string(PITCH_SOURCE_DIR) + "/worlds/keepaway_3v2_walkround.yaml");
  EXPECT_EQ(walk.keepaway.pass, agents::KeepawayPassStyle::kWalkRound);
  EXPECT_EQ(walk.keepaway.per_keeper, w.keepaway.per_keeper);
  EXPECT_EQ(walk.keepaway.keeper_speed, w.keepaway.keeper_speed);
  EXPECT_EQ(walk.learning.alpha.start, w.learning.alpha.start);
  // The earlier setting, kept as a variant.
  const World fast = load_world(std::string(PITCH_SOURCE_DIR) + "/worlds/keepaway_3v2_fast.yaml");
  EXPECT_EQ(fast.learning.lambda, 0.9);
  EXPECT_FALSE(fast.keepaway.per_keeper);
  EXPECT_EQ(fast.keepaway.keeper_speed, 2 * fast.keepaway.taker_speed);
  EXPECT_EQ(fast.keepaway.start, agents::KeepawayStart::kCorners);
  EXPECT_EQ(fast.keepaway.actuator_noise, 0.0);
}

// Every shipped keepaway world's kick-off is the layout keepaway_kickoff computes for it; the
// scaled worlds are 4 v 3 and 5 v 4 on 1.25 and 1.5 times the region.
TEST(KeepawayWorld, ShippedKickOffsAreTheLayoutAndTheScaledWorldsGrow) {
  const std::string dir = std::string(PITCH_SOURCE_DIR) + "/worlds/";
  for (const char* name : {"keepaway_3v2", "keepaway_3v2_walkround", "keepaway_3v2_fast",
                           "keepaway_4v3", "keepaway_5v4"}) {
    const World w = load_world(dir + name + ".yaml");
    sim::WorldDef layout = w.sim;
    agents::keepaway_kickoff(layout, w.keepaway);
    for (int t = 0; t < 2; ++t)
      for (std::size_t i = 0; i < w.sim.teams[t].robots.size(); ++i) {
        const sim::Pose a = w.sim.teams[t].robots[i].start, b = layout.teams[t].robots[i].start;
        EXPECT_NEAR(a.x, b.x, 1e-6) << name;
        EXPECT_NEAR(a.y, b.y, 1e-6) << name;
        EXPECT_NEAR(a.heading, b.heading, 1e-6) << name;
      }
  }
  const World four = load_world(dir + "keepaway_4v3.yaml");
  const World five = load_world(dir + "keepaway_5v4.yaml");
  EXPECT_EQ(four.keepaway.keepers, 4);
  EXPECT_EQ(four.keepaway.takers, 3);
  EXPECT_DOUBLE_EQ(four.keepaway.region, 2.0);
  EXPECT_EQ(five.keepaway.keepers, 5);
  EXPECT_EQ(five.keepaway.takers, 4);
  EXPECT_DOUBLE_EQ(five.keepaway.region, 2.4);
  EXPECT_TRUE(five.keepaway.per_keeper);
}

TEST(KeepawayWorld, RefusesBadStudyKeysWithTheirLocation) {
  EXPECT_NE(error_of({"experiment.learners=each"}).find("experiment.learners"), std::string::npos);
  EXPECT_NE(error_of({"experiment.start_placement=anywhere"}).find("experiment.start_placement"),
            std::string::npos);
  EXPECT_NE(error_of({"experiment.actuator_noise=0.9"}).find("experiment.actuator_noise"),
            std::string::npos);
  EXPECT_NE(error_of({"experiment.kick_noise=-1"}).find("experiment.kick_noise"),
            std::string::npos);
}

TEST(KeepawayWorld, RefusesWhatDoesNotFitWithItsLocation) {
  EXPECT_EQ(error_of({"learning.algo=sarsa"}),
            "--set:1:15: learning.algo: not used by kind 'keepaway' (its state is real-valued: "
            "it learns with sarsa-lambda over tile coding, not with the table of sarsa)");
  EXPECT_NE(error_of({"learning.table=sparse"})
                .find("learning.table: not used by learning.algo "
                      "'sarsa-lambda'"),
            std::string::npos);
  EXPECT_EQ(error_of({"training.checkpoint_every=10"}), "");  // weights are checkpointed
  EXPECT_NE(error_of({"experiment.region=3.0"})
                .find("experiment.region: the 3.000000 m region "
                      "does not fit"),
            std::string::npos);
  EXPECT_NE(error_of({"robot.kicker.enabled=true"})
                .find("robot.kicker: not used by kind "
                      "'keepaway'"),
            std::string::npos);
  EXPECT_NE(error_of({"teams.away.robots=[{start: [-0.6, 0.6, 0]}]"}).find("keepaway is N v N-1"),
            std::string::npos)
      << error_of({"teams.away.robots=[{start: [-0.6, 0.6, 0]}]"});
  EXPECT_NE(error_of({"teams.away.robots.1.start=[1.5, 0.0]"}).find("start inside the region"),
            std::string::npos);
  EXPECT_NE(error_of({"experiment.tiles.tilings=0"}).find("experiment.tiles.tilings: must be in"),
            std::string::npos);
  EXPECT_EQ(error_of({"experiment.centre=[1.5, 0.0]"}),
            "keepaway_3v2.yaml:42:9: teams.home.robots.0.start: keepaway robots start inside the "
            "region (centre [1.500000, 0.000000], side 1.600000 m)");
  EXPECT_NE(error_of({"experiment.pass_spead=1"}).find("unknown key"), std::string::npos);
  EXPECT_NE(error_of({"ball.position=[0.1, 0.1]"}).find("front of keeper 0"), std::string::npos);
}

TEST(KeepawayWorld, SarsaLambdaAndLambdaOnlyWhereTheyApply) {
  const std::string windy = std::string(PITCH_SOURCE_DIR) + "/worlds/gridworld/windy.yaml";
  const std::string shoot = std::string(PITCH_SOURCE_DIR) + "/worlds/shoot_vs_keeper.yaml";
  // The gridworlds and ball finding learn it over unit tiles (tests/cli/sarsa_lambda_cli_test).
  EXPECT_EQ(load_world(windy, {"learning.algo=sarsa-lambda"}).learning.algo,
            learning::Algorithm::SarsaLambda);
  try {
    load_world(shoot, {"learning.algo=sarsa-lambda"});
    FAIL() << "sarsa-lambda accepted on kind shoot";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("kind 'shoot' learns tables"), std::string::npos)
        << e.what();
  }
  try {
    load_world(windy, {"learning.lambda=0.5"});
    FAIL() << "learning.lambda accepted with sarsa";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("learning.lambda: not used by learning.algo 'sarsa'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pitch::worlds
