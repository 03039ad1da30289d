// The seed-stream table: the streams a run draws from its seed are distinct, and their numbers
// are the ones earlier results were made with.
#include "learning/seed_streams.h"

#include <gtest/gtest.h>

#include <iterator>

#include "learning/rng.h"

namespace pitch::learning {
namespace {

TEST(SeedStreams, RunSeedStreamsAreDisjoint) {
  const auto n = std::size(kRunSeedStreams);
  for (std::size_t i = 0; i < n; ++i) {
    const SeedStreamRange& a = kRunSeedStreams[i];
    EXPECT_GT(a.count, 0u) << a.what;
    for (std::size_t j = i + 1; j < n; ++j) {
      const SeedStreamRange& b = kRunSeedStreams[j];
      const bool apart = a.first + a.count <= b.first || b.first + b.count <= a.first;
      EXPECT_TRUE(apart) << a.what << " [" << a.first << ", " << a.first + a.count << ") and "
                         << b.what << " [" << b.first << ", " << b.first + b.count << ") overlap";
    }
  }
}

TEST(SeedStreams, RunSeedStreamsGiveDistinctSeeds) {
  for (std::size_t i = 0; i < std::size(kRunSeedStreams); ++i)
    for (std::size_t j = i + 1; j < std::size(kRunSeedStreams); ++j)
      EXPECT_NE(derive_seed(7, kRunSeedStreams[i].first), derive_seed(7, kRunSeedStreams[j].first))
          << kRunSeedStreams[i].what << " / " << kRunSeedStreams[j].what;
}

TEST(SeedStreams, NumbersAreThoseOfEarlierRuns) {
  // Golden files and reruns of earlier run directories depend on these exact numbers.
  EXPECT_EQ(kFirstActorStream, 0u);
  EXPECT_EQ(kEnvironmentStream, 1000u);
  EXPECT_EQ(kGreedyStream, 1'000'001u);
  EXPECT_EQ(kPlacementStream, 1'000'002u);
  EXPECT_EQ(kShootEvalStream, 2'000'001u);
  EXPECT_EQ(kConfrontationEvalStream, 3'000'001u);
  EXPECT_EQ(kFirstEpisodeStream, 0u);
  EXPECT_EQ(shoot_draw_stream(20, 3), 23u);
  EXPECT_EQ(kFirstRobotStream, 0u);
  EXPECT_EQ(kFirstFaultResetStream, 0u);
  // Every actor of the largest run (64 entities; 10 robots in team play) is below the others.
  EXPECT_LE(64u, kMaxActorStreams);
  EXPECT_LE(kMaxActorStreams, kEnvironmentStream);
}

}  // namespace
}  // namespace pitch::learning
