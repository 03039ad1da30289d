// The drive controller and the scripted drivers, run through the physics.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "agents/drive_controller.h"
#include "agents/scripted_drivers.h"
#include "sim/match.h"

namespace pitch::agents {
namespace {

using sim::Match;
using sim::MatchState;
using sim::Pose;
using sim::Vec2;
using sim::WheelCommand;

constexpr double kPi = std::numbers::pi;

sim::WorldDef world(std::vector<Pose> home, std::vector<Pose> away = {}) {
  sim::WorldDef def;
  for (int team = 0; team < 2; ++team) {
    for (const Pose& p : team == 0 ? home : away) {
      sim::RobotDef robot;
      robot.start = p;
      def.teams[team].robots.push_back(robot);
    }
  }
  return def;
}

TEST(DriveTo, StopsAtTheTargetAndRejectsNaN) {
  const sim::RobotDef robot;
  const WheelCommand at = drive_to({0.1, 0.2, 0.5}, {0.101, 0.2}, robot);
  EXPECT_EQ(at.left, 0.0);
  EXPECT_EQ(at.right, 0.0);
  const WheelCommand nan =
      drive_to({0, 0, 0}, {std::numeric_limits<double>::quiet_NaN(), 0}, robot);
  EXPECT_EQ(nan.left, 0.0);
  EXPECT_EQ(nan.right, 0.0);
}

TEST(DriveTo, TurnsInPlaceTowardATargetAbeamAndDrivesStraightAtOneAhead) {
  const sim::RobotDef robot;
  const WheelCommand abeam = drive_to({0, 0, 0}, {0.0, 0.15}, robot);
  EXPECT_NEAR(abeam.left, -abeam.right, 1e-12);
  EXPECT_GT(abeam.right, 0.0);  // counter-clockwise
  const WheelCommand ahead = drive_to({0, 0, 0}, {1.0, 0.0}, robot);
  EXPECT_NEAR(ahead.left, robot.max_wheel_speed, 1e-12);
  EXPECT_NEAR(ahead.right, robot.max_wheel_speed, 1e-12);
  const WheelCommand behind = drive_to({0, 0, 0}, {-1.0, 0.0}, robot);
  EXPECT_NEAR(behind.left, -robot.max_wheel_speed, 1e-12);
  DriveParams forward_only;
  forward_only.allow_reverse = false;
  const WheelCommand turn = drive_to({0, 0, 0}, {-1.0, 0.01}, robot, forward_only);
  EXPECT_NEAR(turn.left, -turn.right, 1e-12);
}

TEST(DriveTo, WheelSpeedsStayWithinTheLimit) {
  const sim::RobotDef robot;
  for (int k = 0; k < 72; ++k) {
    const double a = k * kPi / 36;
    for (double d : {0.01, 0.1, 1.0}) {
      const WheelCommand c = drive_to({0, 0, 0.2}, {d * std::cos(a), d * std::sin(a)}, robot);
      EXPECT_LE(std::abs(c.left), robot.max_wheel_speed + 1e-12);
      EXPECT_LE(std::abs(c.right), robot.max_wheel_speed + 1e-12);
    }
  }
}

struct Approach {
  double reach_time = -1.0;  ///< first time within kTolerance, s
  double path = 0.0;         ///< distance driven, m
  double worst_after = 0.0;  ///< largest distance from the target after reaching it, m
  double final_distance = 0.0;
};

constexpr double kTolerance = 0.01;

// Drives robot 0 to target for `seconds` and measures the approach.
Approach approach(Pose start, Vec2 target, double seconds = 2.0) {
  sim::WorldDef def = world({start});
  def.ball.position = {1.8, 1.3};  // out of the way
  Match match(def);
  const sim::RobotDef& robot = match.robot_def(0);
  Approach a;
  Vec2 previous = start.position();
  const int n = static_cast<int>(seconds / def.physics.dt);
  for (int i = 0; i < n; ++i) {
    const WheelCommand c = drive_to(match.state().robots[0].pose, target, robot);
    const MatchState& s = match.step(std::vector<WheelCommand>{c});
    const Vec2 p = s.robots[0].pose.position();
    a.path += (p - previous).norm();
    previous = p;
    const double dist = (p - target).norm();
    if (a.reach_time < 0.0 && dist < kTolerance) a.reach_time = s.time;
    if (a.reach_time >= 0.0) a.worst_after = std::max(a.worst_after, dist);
    a.final_distance = dist;
  }
  return a;
}

// A neighbouring grid cell 10-20 cm away in any direction, from any heading: reached quickly,
// along a nearly straight path, and held without overshoot or orbiting.
TEST(DriveTo, ReachesNearbyPointsQuicklyWithoutOrbiting) {
  for (double heading : {0.0, 1.3, -2.4}) {
    for (double dist : {0.10, 0.14, 0.20}) {
      for (int k = 0; k < 12; ++k) {
        const double a = k * kPi / 6 + 0.1;
        const Pose start{-0.5, 0.2, heading};
        const Vec2 target{start.x + dist * std::cos(a), start.y + dist * std::sin(a)};
        const Approach r = approach(start, target);
        SCOPED_TRACE(::testing::Message()
                     << "heading " << heading << " dist " << dist << " bearing " << a);
        ASSERT_GE(r.reach_time, 0.0) << "never reached, final distance " << r.final_distance;
        EXPECT_LT(r.reach_time, 0.8);
        EXPECT_LT(r.path, 1.25 * dist + 0.01) << "the path wandered";
        EXPECT_LT(r.worst_after, kTolerance) << "overshot or orbited after reaching";
        EXPECT_LT(r.final_distance, 0.006);
      }
    }
  }
}

TEST(DriveTo, BacksUpToATargetBehind) {
  const Approach r = approach({0.0, 0.0, 0.0}, {-0.15, 0.02});
  ASSERT_GE(r.reach_time, 0.0);
  EXPECT_LT(r.reach_time, 0.6);
  EXPECT_LT(r.path, 0.2);
}

TEST(Drivers, UnknownNameThrows) {
  EXPECT_THROW(make_driver("dance", world({}), 1), std::invalid_argument);
  for (std::string_view name : driver_names()) EXPECT_NE(make_driver(name, world({}), 1), nullptr);
}

TEST(Drivers, IdleStandsStill) {
  const sim::WorldDef def = world({{-1, 0, 0}}, {{1, 0, kPi}});
  Match match(def);
  auto driver = make_driver("idle", def, 1);
  std::vector<WheelCommand> c(2, WheelCommand{1.0, 1.0, true});
  driver->commands(match.state(), c);
  for (const WheelCommand& w : c) {
    EXPECT_EQ(w.left, 0.0);
    EXPECT_EQ(w.right, 0.0);
    EXPECT_FALSE(w.kick);
  }
}

std::vector<std::uint64_t> random_episode(std::uint64_t seed, Driver* reuse = nullptr) {
  const sim::WorldDef def = world({{-1, 0, 0}, {-1, 0.5, 0}}, {{1, 0, kPi}});
  Match match(def);
  auto own = make_driver("random", def, seed);
  Driver& driver = reuse ? *reuse : *own;
  std::vector<WheelCommand> c(3);
  std::vector<std::uint64_t> hashes;
  for (int i = 0; i < 300; ++i) {
    driver.commands(match.state(), c);
    hashes.push_back(sim::hash_state(match.step(c)));
  }
  EXPECT_EQ(match.state().fault, sim::Fault::kNone);
  return hashes;
}

TEST(Drivers, RandomIsSeeded) {
  const auto a = random_episode(7), b = random_episode(7), c = random_episode(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.back(), c.back());
  // Reset restarts the streams.
  const sim::WorldDef def = world({{-1, 0, 0}, {-1, 0.5, 0}}, {{1, 0, kPi}});
  auto driver = make_driver("random", def, 7);
  random_episode(0, driver.get());
  driver->reset();
  EXPECT_EQ(random_episode(0, driver.get()), a);
}

TEST(Drivers, RandomChangesCommandsEveryHalfSecond) {
  const sim::WorldDef def = world({{-1, 0, 0}});
  Match match(def);
  auto driver = make_driver("random", def, 3);
  std::vector<WheelCommand> c(1);
  int changes = 0;
  double previous = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < 300; ++i) {  // 5 s
    driver->commands(match.state(), c);
    if (c[0].left != previous) ++changes;
    previous = c[0].left;
    EXPECT_LE(std::abs(c[0].left), match.robot_def(0).max_wheel_speed);
    match.step(c);
  }
  EXPECT_EQ(changes, 10);
}

// Chase gets behind the ball and pushes it into the goal it attacks.
int chase_goals(int team, Pose start, Vec2 ball, double seconds) {
  sim::WorldDef def = team == 0 ? world({start}) : world({}, {start});
  def.ball.position = ball;
  Match match(def);
  auto driver = make_driver("chase", def, 1);
  std::vector<WheelCommand> c(1);
  for (int i = 0; i < static_cast<int>(seconds / def.physics.dt); ++i) {
    driver->commands(match.state(), c);
    if (match.step(c).events.goal_team >= 0) break;
  }
  EXPECT_EQ(match.state().fault, sim::Fault::kNone);
  return match.record().goals[team];
}

TEST(Drivers, ChaseScores) {
  EXPECT_EQ(chase_goals(0, {-1.0, 0.5, 0.0}, {0.5, -0.3}, 20.0), 1);
  // Starting on the wrong side of the ball: it must go round, not push it into its own goal.
  EXPECT_EQ(chase_goals(0, {1.2, 0.1, kPi}, {0.6, 0.0}, 20.0), 1);
  EXPECT_EQ(chase_goals(1, {-0.5, -0.6, 0.0}, {0.0, 0.4}, 20.0), 1);
}

TEST(Drivers, ChaseTeamsPlayWithoutFaults) {
  const sim::WorldDef def = world({{-1, 0.3, 0}, {-1, -0.3, 0}}, {{1, 0.3, kPi}, {1, -0.3, kPi}});
  Match match(def);
  auto driver = make_driver("chase", def, 1);
  std::vector<WheelCommand> c(4);
  double ball_travel = 0.0;
  for (int i = 0; i < 1800; ++i) {
    driver->commands(match.state(), c);
    const Vec2 before = match.state().ball.position;
    ball_travel += (match.step(c).ball.position - before).norm();
  }
  EXPECT_EQ(match.state().fault, sim::Fault::kNone);
  EXPECT_GT(ball_travel, 0.5);
  EXPECT_GT(match.record().possessions[0] + match.record().possessions[1], 0);
}

}  // namespace
}  // namespace pitch::agents
