#include "sim/match_state.h"

#include <gtest/gtest.h>

#include <cstring>
#include <type_traits>

namespace pitch::sim {
namespace {

MatchState sample() {
  MatchState s;
  s.tick = 42;
  s.time = 0.7;
  s.ball = {{0.1, -0.2}, {1.5, 0.0}};
  s.robot_count = 2;
  s.robots[0] = {0, {-1.0, 0.5, 0.3}, {0.2, 0.1}, 1.0};
  s.robots[1] = {1, {1.0, -0.5, -2.0}, {0.0, 0.0}, 0.0};
  s.score = {1, 0};
  s.possession = {0, 0};
  return s;
}

TEST(MatchState, IsPlainData) {
  EXPECT_TRUE(std::is_trivially_copyable_v<MatchState>);
  const MatchState a = sample();
  const MatchState b = a;
  EXPECT_EQ(hash_state(a), hash_state(b));
}

TEST(MatchState, HashSeesEveryField) {
  const std::uint64_t h = hash_state(sample());
  const auto differs = [&](auto change) {
    MatchState s = sample();
    change(s);
    return hash_state(s) != h;
  };
  EXPECT_TRUE(differs([](MatchState& s) { s.tick++; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.time += 1e-15; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.ball.position.x = std::nextafter(0.1, 1.0); }));
  EXPECT_TRUE(differs([](MatchState& s) { s.ball.velocity.y = -0.0; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.robots[1].pose.heading += 1e-12; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.robots[0].angular_velocity = 0.0; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.robots[1].team = 0; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.score = {0, 1}; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.possession = {1, 1}; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.events.steal_team = 1; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.events.goal_team = 0; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.events.possession_changed = true; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.fault = Fault::kOverSpeed; }));
  EXPECT_TRUE(differs([](MatchState& s) { s.robot_count = 1; }));
  // Unused robot slots are not part of the state.
  EXPECT_FALSE(differs([](MatchState& s) { s.robots[5].pose.x = 3.0; }));
}

TEST(MatchState, HashIsStableAcrossBuilds) {
  // Pins the hash function itself (FNV-1a over 64-bit words + splitmix finaliser).
  EXPECT_EQ(hash_state(MatchState{}), 0xb85d78204ee78c46ULL)
      << std::hex << hash_state(MatchState{});
}

TEST(MatchState, FaultNames) {
  EXPECT_STREQ(to_string(Fault::kNone), "none");
  EXPECT_STREQ(to_string(Fault::kNanCommand), "nan_command");
  EXPECT_STREQ(to_string(Fault::kBallEscaped), "ball_escaped");
}

}  // namespace
}  // namespace pitch::sim
