// The world's seeded physics noise (sim::NoiseDef): off changes nothing, on is reproducible for
// one seed and differs between seeds; the generator is portable.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "sim/match.h"
#include "sim/noise.h"
#include "sim_test_util.h"

namespace pitch::sim {
namespace {

WorldDef noisy_world(double kickoff, double wheel, std::uint64_t seed) {
  WorldDef def = testing::make_world({{-0.6, 0.1, 0.0}}, {{0.6, -0.1, 3.14159}});
  def.seed = seed;
  def.noise.kickoff_jitter = kickoff;
  def.noise.wheel_jitter = wheel;
  return def;
}

// Both robots drive forward and turn a little: contacts with the ball and walls.
std::vector<std::uint64_t> hashes(Match& match, int n) {
  std::vector<std::uint64_t> out;
  for (int t = 0; t < n; ++t) {
    const std::vector<WheelCommand> c = {{1.0, 0.9}, {0.8, 1.0}};
    out.push_back(hash_state(match.step(c)));
  }
  return out;
}

TEST(NoiseRng, SameSeedSameStreamOtherSeedOther) {
  NoiseRng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(NoiseRng, SymmetricStaysInItsInterval) {
  NoiseRng rng(7);
  double lo = 1.0, hi = -1.0;
  for (int i = 0; i < 10000; ++i) {
    const double x = rng.symmetric(0.25);
    ASSERT_GE(x, -0.25);
    ASSERT_LT(x, 0.25);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  EXPECT_LT(lo, -0.24);  // both ends are reached: not a one-sided draw
  EXPECT_GT(hi, 0.24);
}

// A fixed value pins the generator (computed independently from the splitmix64 reference).
TEST(NoiseRng, GoldenFirstValue) {
  NoiseRng rng(1);
  const std::uint64_t x = rng.next();
  EXPECT_EQ(x, 0xe35cda2bf2d97dc0ULL) << "first value 0x" << std::hex << x;
}

TEST(Noise, OffIsTheNoiseFreePhysicsWhateverTheSeed) {
  Match plain(noisy_world(0.0, 0.0, 1)), other_seed(noisy_world(0.0, 0.0, 99));
  EXPECT_EQ(hashes(plain, 600), hashes(other_seed, 600));
  plain.reset(12345);  // an explicit noise seed changes nothing without noise
  Match fresh(noisy_world(0.0, 0.0, 1));
  EXPECT_EQ(hashes(plain, 600), hashes(fresh, 600));
}

TEST(Noise, WheelJitterSameSeedIdenticalOtherSeedDiffers) {
  for (std::uint64_t seed : {1u, 2u, 77u}) {
    SCOPED_TRACE(seed);
    Match a(noisy_world(0.0, 0.05, seed)), b(noisy_world(0.0, 0.05, seed));
    Match c(noisy_world(0.0, 0.05, seed + 1000)), quiet(noisy_world(0.0, 0.0, seed));
    const auto ha = hashes(a, 600);
    EXPECT_EQ(ha, hashes(b, 600));
    EXPECT_NE(ha.back(), hashes(c, 600).back());
    EXPECT_NE(ha.back(), hashes(quiet, 600).back());
  }
}

TEST(Noise, KickoffJitterMovesTheStartWithinItsBound) {
  const WorldDef def = noisy_world(0.03, 0.0, 5);
  Match a(def), b(def), c(noisy_world(0.03, 0.0, 6));
  const MatchState& s = a.state();
  const double dx = s.ball.position.x - def.ball.position.x;
  const double dy = s.ball.position.y - def.ball.position.y;
  EXPECT_TRUE(dx != 0.0 || dy != 0.0);
  EXPECT_LE(std::abs(dx), 0.03 + 1e-6);  // Box2D keeps positions as float
  EXPECT_LE(std::abs(dy), 0.03 + 1e-6);
  for (int i = 0; i < 2; ++i) {
    const Pose& start = a.robot_def(i).start;
    EXPECT_LE(std::abs(s.robots[i].pose.x - start.x), 0.03 + 1e-6);
    EXPECT_LE(std::abs(s.robots[i].pose.y - start.y), 0.03 + 1e-6);
    EXPECT_EQ(s.robots[i].pose.heading, b.state().robots[i].pose.heading);
  }
  EXPECT_EQ(hash_state(a.state()), hash_state(b.state()));
  EXPECT_NE(hash_state(a.state()), hash_state(c.state()));
  EXPECT_EQ(hashes(a, 300), hashes(b, 300));
}

// reset() draws from the world seed again (as a fresh match); reset(seed) gives another episode.
TEST(Noise, ResetRestartsTheNoiseResetWithASeedChangesIt) {
  const WorldDef def = noisy_world(0.03, 0.05, 9);
  Match reused(def);
  const auto first = hashes(reused, 300);
  reused.reset();
  EXPECT_EQ(hashes(reused, 300), first);
  reused.reset(10);
  const auto other = hashes(reused, 300);
  EXPECT_NE(other.back(), first.back());
  reused.reset(10);
  EXPECT_EQ(hashes(reused, 300), other);
}

TEST(Noise, BadAmplitudesAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [kickoff, wheel] :
       std::vector<std::pair<double, double>>{{-0.01, 0.0},
                                              {0.0, -1.0},
                                              {nan, 0.0},
                                              {0.0, nan},
                                              {std::numeric_limits<double>::infinity(), 0.0}}) {
    SCOPED_TRACE(std::to_string(kickoff) + " " + std::to_string(wheel));
    EXPECT_THROW(Match(noisy_world(kickoff, wheel, 1)), std::invalid_argument);
  }
}

}  // namespace
}  // namespace pitch::sim
