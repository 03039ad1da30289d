// pitch::worlds World: everything one world file (with its `extends` bases and `--set`
// overrides) says, as plain validated structs, plus the resolved YAML and its content hash.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agents/ball_finding_def.h"
#include "agents/confrontation.h"
#include "agents/keepaway_def.h"
#include "agents/shoot_def.h"
#include "learning/algorithm.h"
#include "learning/gridworld.h"
#include "learning/learner_defaults.h"
#include "learning/schedule.h"
#include "sim/world_def.h"

namespace pitch::worlds {

/// The `learning` section: which learner and its hyperparameters. The defaults are
/// learning::LearnerDefaults (the same as learning::LearnerConfig's).
struct LearningDef {
  using Defaults = learning::LearnerDefaults;
  learning::Algorithm algo = Defaults::kAlgo;
  /// A number, `visits` (1/n) or a decay, as read; to_learner_config checks it.
  learning::Schedule alpha{learning::ScheduleDecay::Constant, Defaults::kAlpha, Defaults::kAlpha,
                           1};
  double gamma = Defaults::kGamma;  ///< discount in [0, 1]
  learning::Schedule epsilon{learning::ScheduleDecay::Constant, Defaults::kEpsilon,
                             Defaults::kEpsilon, 1};
  std::int64_t entities =
      Defaults::kEntities;            ///< optimized-sarsa learners in a single-agent world
  double beta = Defaults::kBeta;      ///< weight of shared experience
  double lambda = Defaults::kLambda;  ///< sarsa-lambda's trace decay
  learning::TableKind table = Defaults::kTable;
  double initial_q = Defaults::kInitialQ;  ///< initial table values
  /// Refuse a table larger than this (MiB).
  std::int64_t max_table_mb = static_cast<std::int64_t>(Defaults::kMaxTableBytes >> 20);
};

/// The `training` section.
struct TrainingDef {
  std::int64_t episodes = 100;
  std::int64_t checkpoint_every = 0;  ///< 0: no checkpoints
};

/// The most placements or kick-offs a final evaluation takes (`evaluation.placements`,
/// `pitch train --placements`, `pitch eval --placements`, a checkpoint's options).
inline constexpr std::int64_t kMaxPlacements = 100'000;

/// The `evaluation` section: how the finished run's greedy policy is evaluated.
struct EvaluationDef {
  /// Ball finding: also from this many seeded random placements (0: from the start only);
  /// shoot, team play, keepaway: this many evaluation episodes instead of the experiment's
  /// `eval_episodes` (0: those). Not used by a gridworld.
  std::int64_t placements = 0;
};

/// Which experiment the world sets up (`experiment.kind`).
enum class ExperimentKind { kNone, kGridworld, kBallFinding, kShoot, kConfrontation, kKeepaway };

/// A loaded world.
struct World {
  std::string path;  ///< the file it was loaded from
  std::string name;
  std::uint64_t seed = sim::kDefaultSeed;
  sim::WorldDef sim;  ///< the physics (defaults when the world has none)
  ExperimentKind kind = ExperimentKind::kNone;
  learning::GridworldSpec gridworld;       ///< when kind == kGridworld
  agents::BallFindingDef ball_finding;     ///< when kind == kBallFinding
  agents::ShootDef shoot;                  ///< when kind == kShoot
  agents::ConfrontationDef confrontation;  ///< when kind == kConfrontation
  agents::KeepawayDef keepaway;            ///< when kind == kKeepaway
  LearningDef learning;
  TrainingDef training;
  EvaluationDef evaluation;
  std::string resolved_yaml;       ///< the merged config, canonical YAML
  std::uint64_t content_hash = 0;  ///< FNV-1a 64 of resolved_yaml
};

/// The name of an experiment kind as written in YAML.
const char* kind_name(ExperimentKind kind);

}  // namespace pitch::worlds
