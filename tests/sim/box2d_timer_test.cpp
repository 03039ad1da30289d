// Box2D's profiling timers read no clock in a program that links pitch::sim (sim/box2d_timer.cpp):
// libbox2d's own calls bind to pitch's b2Timer, so a match's world step spends no time reading
// the clock, and the physics is the same bit for bit (the golden hashes of determinism_test.cpp).
#include <box2d/b2_timer.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "sim/match.h"
#include "sim_test_util.h"

namespace pitch::sim {
namespace {

TEST(Box2dTimer, ReadsNoClockInAProgramThatLinksTheSim) {
  Match match(testing::make_world({Pose{-0.5, 0.0, 0.0}}));
  match.set_ball({0.0, 0.0}, {-1.0, 0.0});  // rolls into the robot: contacts and TOI
  const std::vector<WheelCommand> forward = {WheelCommand{1.0, 1.0}};
  for (int i = 0; i < 200; ++i) match.step(forward);
  b2Timer timer;
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // Box2D's own timer would give about 5 ms here.
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f);
}

}  // namespace
}  // namespace pitch::sim
