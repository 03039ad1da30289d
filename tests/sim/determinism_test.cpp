// Same world and commands give bit-identical snapshots; different commands do not.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <vector>

#include "sim/match.h"
#include "sim_test_util.h"

namespace pitch::sim {
namespace {

constexpr double kPi = std::numbers::pi;

WorldDef duel_world() {
  WorldDef def = testing::make_world({{-0.6, 0.1, 0.0}, {-1.2, -0.6, 0.5}},
                                     {{0.6, -0.1, kPi}, {1.2, 0.6, -2.5}});
  def.teams[0].robots[0].kicker.enabled = true;
  def.ball.position = {0.0, 0.02};
  return def;
}

// A scripted drive with contacts: everyone charges the ball, turns, charges again and kicks.
std::vector<WheelCommand> script(std::int64_t tick, int robots) {
  std::vector<WheelCommand> c(robots);
  for (int i = 0; i < robots; ++i) {
    const std::int64_t phase = (tick + 17 * i) % 150;
    if (phase < 90) {
      c[i] = {1.0, 1.0, phase % 20 == 0};
    } else if (phase < 110) {
      c[i] = {-0.7, 0.7};
    } else {
      c[i] = {0.4 + 0.1 * i, 1.2 - 0.2 * i};
    }
  }
  return c;
}

std::vector<std::uint64_t> episode_hashes(Match& match, int n, int perturb_tick = -1) {
  std::vector<std::uint64_t> hashes;
  for (int t = 0; t < n; ++t) {
    std::vector<WheelCommand> c = script(t, match.robot_count());
    if (t == perturb_tick) c[0].left = -c[0].left;
    hashes.push_back(hash_state(match.step(c)));
  }
  return hashes;
}

// The golden hash after a fixed scripted episode. A change here means the physics changed:
// update the constant only when that is intended (and say why in the commit).
TEST(Determinism, GoldenHash) {
  Match match(duel_world());
  const std::uint64_t h = episode_hashes(match, 1200).back();
  EXPECT_GT((match.state().ball.position - Vec2{0.0, 0.02}).norm(), 0.1) << "nobody hit the ball";
  EXPECT_EQ(match.state().fault, Fault::kNone);
  EXPECT_EQ(h, 0xa8dfd0951be13ad9ULL) << "final hash 0x" << std::hex << h;
}

TEST(Determinism, SameRunTwice) {
  Match a(duel_world()), b(duel_world());
  EXPECT_EQ(episode_hashes(a, 900), episode_hashes(b, 900));
}

TEST(Determinism, DifferentCommandsDiffer) {
  Match a(duel_world()), b(duel_world());
  const auto ha = episode_hashes(a, 900);
  const auto hb = episode_hashes(b, 900, 300);
  EXPECT_EQ(ha[299], hb[299]);
  EXPECT_NE(ha.back(), hb.back());
}

// A second episode after reset() equals a fresh first one, referee record included.
TEST(Determinism, ResetEqualsFresh) {
  Match reused(duel_world());
  const auto first = episode_hashes(reused, 900);
  const RefereeRecord first_record = reused.record();
  reused.set_ball({0.5, 0.5}, {1.0, 0.0});  // leftovers that reset must clear
  reused.reset();
  EXPECT_EQ(reused.state().tick, 0);
  EXPECT_EQ(reused.record().possessions[0] + reused.record().possessions[1], 0);
  Match fresh(duel_world());
  EXPECT_EQ(hash_state(reused.state()), hash_state(fresh.state()));
  EXPECT_EQ(episode_hashes(reused, 900), first);
  EXPECT_EQ(reused.record().possessions, first_record.possessions);
  EXPECT_EQ(reused.record().possession_time, first_record.possession_time);
  EXPECT_EQ(reused.record().steals, first_record.steals);
}

TEST(Determinism, MovedMatchContinuesTheSameEpisode) {
  Match a(duel_world()), b(duel_world());
  episode_hashes(a, 100);
  episode_hashes(b, 100);
  Match moved(std::move(a));
  std::vector<Match> many;
  many.push_back(std::move(moved));
  for (int t = 100; t < 300; ++t) {
    const auto c = script(t, 4);
    ASSERT_EQ(hash_state(many[0].step(c)), hash_state(b.step(c)));
  }
}

}  // namespace
}  // namespace pitch::sim
