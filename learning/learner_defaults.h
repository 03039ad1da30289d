// pitch::learning: the default of every learner setting, written once.
#pragma once

#include <cstdint>

#include "learning/algorithm.h"
#include "learning/table_errors.h"

namespace pitch::learning {

/// The default of every learner setting, written once: LearnerConfig's initialisers and the
/// world file's `learning` section (worlds::LearningDef) both take them from here.
struct LearnerDefaults {
  static constexpr Algorithm kAlgo = Algorithm::Sarsa;
  static constexpr double kAlpha = 0.5;    ///< constant alpha
  static constexpr double kGamma = 0.99;   ///< discount
  static constexpr double kEpsilon = 0.1;  ///< constant epsilon
  static constexpr int kEntities = 4;      ///< OptimizedSarsa's K in a single-agent world
  static constexpr double kBeta = 1.0;     ///< weight of shared experience
  static constexpr TableKind kTable = TableKind::Dense;
  static constexpr double kInitialQ = 0.0;
  static constexpr double kLambda = 0.0;  ///< sarsa-lambda's trace decay (the keepaway study's)
  static constexpr std::uint64_t kMaxTableBytes = kDefaultMaxTableBytes;  ///< per table
};

/// The most episodes a run may train (the world's training.episodes, `pitch train --episodes`,
/// training.checkpoint_every and a checkpoint's counters are all checked against it).
inline constexpr std::int64_t kMaxEpisodes = 100'000'000;

}  // namespace pitch::learning
