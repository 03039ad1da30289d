// pitch::learning: every derive_seed stream number of the project, in one table. A run seeds
// everything from its one seed through derive_seed(seed, stream); two uses of the same parent
// seed must use different streams, or their draws would be the same. The numbers are part of
// the results (golden files and bit-identical reruns depend on them): never renumber one.
#pragma once

#include <cstdint>

namespace pitch::learning {

// --- Streams of a run's seed (World::seed, Trainer::seed()) -------------------------------------

/// Actor i of a Trainer (and, single-agent, its environment copy) uses stream i, for
/// i < kMaxActorStreams (entities <= 64, team play <= 10 robots).
inline constexpr std::uint64_t kFirstActorStream = 0;
/// Actor streams stay below this (the first stream that is not an actor's).
inline constexpr std::uint64_t kMaxActorStreams = 1000;
/// A multi-agent environment's own Rng (learning::Trainer).
inline constexpr std::uint64_t kEnvironmentStream = 1000;
/// The greedy rollout after training: gridworld (tools/runs/gridworld_experiment.cpp) and
/// ball finding's greedy path from the world's start (tools/runs/ball_finding_experiment.cpp).
inline constexpr std::uint64_t kGreedyStream = 1'000'001;
/// Ball finding's evaluation placements after training (tools/runs/ball_finding_experiment.cpp).
inline constexpr std::uint64_t kPlacementStream = kGreedyStream + 1;
/// The shoot experiment's evaluation seed (tools/runs/shoot_experiment.cpp).
inline constexpr std::uint64_t kShootEvalStream = 2'000'001;
/// The confrontation experiment's evaluation seed (tools/runs/confrontation_experiment.cpp).
inline constexpr std::uint64_t kConfrontationEvalStream = 3'000'001;
/// Keepaway's evaluation kick-offs (learned and benchmark policies on the same ones).
inline constexpr std::uint64_t kKeepawayEvalStream = 4'000'001;
/// `pitch simulate` (tools/runs/simulate.cpp, no learners): the match is reset after fault f
/// with stream f (0, 1, ...), so these may reuse the actors' numbers.
inline constexpr std::uint64_t kFirstFaultResetStream = 0;

// --- Streams of a derived seed ------------------------------------------------------------------

/// Evaluation episode i of an evaluation seed (agents/ball_finding_eval, agents/shoot_eval,
/// tools/runs/confrontation_eval and the confrontation experiment's checkpoints) is placed
/// from stream i.
inline constexpr std::uint64_t kFirstEpisodeStream = 0;
/// agents/shoot_eval: the policy's draws in episode i of n use stream n + i (after the n
/// placements).
constexpr std::uint64_t shoot_draw_stream(std::uint64_t episodes, std::uint64_t i) {
  return kFirstEpisodeStream + episodes + i;
}
/// agents/scripted_drivers (RandomDriver): robot i of the driver's seed uses stream i.
inline constexpr std::uint64_t kFirstRobotStream = 0;

/// One stream range of a run's seed: [first, first + count).
struct SeedStreamRange {
  const char* what;
  std::uint64_t first;
  std::uint64_t count;
};

/// The streams a training run draws from its seed, for checking that they are disjoint.
inline constexpr SeedStreamRange kRunSeedStreams[] = {
    {"actors", kFirstActorStream, kMaxActorStreams},
    {"environment", kEnvironmentStream, 1},
    {"greedy rollout", kGreedyStream, 1},
    {"ball-finding placements", kPlacementStream, 1},
    {"shoot evaluation", kShootEvalStream, 1},
    {"confrontation evaluation", kConfrontationEvalStream, 1},
    {"keepaway evaluation", kKeepawayEvalStream, 1},
};

}  // namespace pitch::learning
