// Faults end the episode with a counted fault and never crash; steps are no-ops until reset.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "sim/match.h"
#include "sim_test_util.h"

namespace pitch::sim {
namespace {

using testing::make_world;

WorldDef one_robot() {
  return make_world({{-1.0, 0.0, 0.0}});
}

void expect_stopped(Match& match, Fault fault) {
  const MatchState before = match.state();
  EXPECT_EQ(before.fault, fault) << to_string(before.fault);
  EXPECT_EQ(match.record().faults, 1);
  for (int i = 0; i < 5; ++i) match.step(std::vector<WheelCommand>(match.robot_count()));
  EXPECT_EQ(hash_state(match.state()), hash_state(before)) << "a faulted match kept stepping";
  EXPECT_EQ(match.record().faults, 1);
  match.reset();
  EXPECT_EQ(match.state().fault, Fault::kNone);
  EXPECT_EQ(match.record().faults, 0);
  match.step(std::vector<WheelCommand>(match.robot_count()));
  EXPECT_EQ(match.state().tick, 1);
}

TEST(Fault, NanCommand) {
  Match match(one_robot());
  match.step(std::vector<WheelCommand>{{0.5, 0.5}});
  match.step(std::vector<WheelCommand>{{std::numeric_limits<double>::quiet_NaN(), 0.5}});
  EXPECT_EQ(match.state().tick, 1);
  expect_stopped(match, Fault::kNanCommand);
}

TEST(Fault, InfiniteCommand) {
  Match match(one_robot());
  match.step(std::vector<WheelCommand>{{0.0, std::numeric_limits<double>::infinity()}});
  expect_stopped(match, Fault::kNanCommand);
}

TEST(Fault, AbsurdBallSpeed) {
  Match match(one_robot());
  match.set_ball({0.0, 0.0}, {500.0, 0.0});
  match.step(std::vector<WheelCommand>(1));
  expect_stopped(match, Fault::kOverSpeed);
}

TEST(Fault, BallOutsideTheField) {
  Match match(one_robot());
  match.set_ball({0.0, 3.0});
  match.step(std::vector<WheelCommand>(1));
  expect_stopped(match, Fault::kBallEscaped);
}

TEST(Fault, NonFiniteBall) {
  Match match(one_robot());
  match.set_ball({std::numeric_limits<double>::quiet_NaN(), 0.0});
  expect_stopped(match, Fault::kNonFinite);
}

TEST(Fault, RobotOutsideTheField) {
  Match match(one_robot());
  match.set_robot_pose(0, {5.0, 0.0, 0.0});
  match.step(std::vector<WheelCommand>(1));
  expect_stopped(match, Fault::kRobotEscaped);
}

TEST(Fault, WrongCommandCountThrows) {
  Match match(one_robot());
  EXPECT_THROW(match.step(std::vector<WheelCommand>(2)), std::invalid_argument);
  EXPECT_THROW(match.step({}), std::invalid_argument);
}

TEST(Fault, BadWorldsAreRejected) {
  WorldDef def = make_world({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
  EXPECT_THROW(Match{def}, std::invalid_argument);
  def = one_robot();
  def.physics.dt = 0.0;
  EXPECT_THROW(Match{def}, std::invalid_argument);
  def = one_robot();
  def.teams[0].robots[0].mass = -1.0;
  EXPECT_THROW(Match{def}, std::invalid_argument);
}

}  // namespace
}  // namespace pitch::sim
