// pitch::runs keepaway weights of a finished run: the one reader of a keepaway run's learned
// keepers (weights.lweights), with the check that they were learned in the run's world. Used by
// `pitch eval` (run_eval.cpp) and by the renders and replays (tools/report/keepaway_render).
#pragma once

#include "learning/linear_sarsa.h"
#include "tools/runs/run_reader.h"

namespace pitch::runs {

/// The greedy learner of keepaway run `run`: its weights.lweights read into a learner of the
/// run's tile coding (agents::keepaway_tile_coding of config.yaml's experiment). InputError
/// naming the file for a missing, unreadable or corrupt file, sizes of another tile coding, or
/// weights whose world hash is not config.yaml's (learned in another world).
learning::LinearSarsaLambda load_keepaway_weights(const RunFiles& run);

}  // namespace pitch::runs
