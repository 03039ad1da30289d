// pitch team training: a confrontation world (experiment.kind: confrontation) trained into a run
// directory by the multi-agent TeamTrainer; train_world dispatches here.
#pragma once

#include <nlohmann/json.hpp>

#include "tools/runs/train_job.h"
#include "worlds/world.h"

namespace pitch::runs {

/// Trains the home team of `world` (learning.algo sarsa or optimized-sarsa; head to head the
/// away team with experiment.opponent.algo) and writes metrics.csv, summary.json (with the
/// greedy evaluation at experiment.checkpoints points), one Q table per learner and the
/// recorded episodes' trajectories; returns summary.json.
nlohmann::json train_confrontation(const worlds::World& world, const TrainJob& job);

}  // namespace pitch::runs
