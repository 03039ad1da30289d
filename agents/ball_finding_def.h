// pitch::agents ball-finding experiment definition (the paper's section 4.1): plain data
// filled from a world file's `experiment:` section (kind: ball_finding) by worlds/.
#pragma once

#include <cstdint>

#include "sim/types.h"

namespace pitch::agents {

/// The area grid over the field: cols x rows cells plus the two goal pockets.
struct GridDef {
  int cols = 40;  ///< cells along x (field length)
  int rows = 40;  ///< cells along y (field width)

  friend bool operator==(const GridDef&, const GridDef&) = default;
};

/// When a macro-action's decision epoch ends.
struct EpochDef {
  double tolerance = 0.3;  ///< reached when within this share of the cell size of the target centre
  double timeout = 1.5;    ///< seconds; the epoch ends here even if the target was not reached
  double stay = 0.1;       ///< seconds a stay (or a move into a wall) brakes in place

  friend bool operator==(const EpochDef&, const EpochDef&) = default;
};

/// Ball finding: one robot (home robot 0) learns to reach the ball's area.
/// When a ball-finding run counts as converged (`experiment.convergence`): the greedy path from
/// the fixed start, evaluated after every episode, needs at most optimal + tolerance decisions
/// for `window` consecutive evaluations; converged_episode is the first of them.
struct ConvergenceDef {
  int window = 5;     ///< consecutive evaluations (>= 1)
  int tolerance = 0;  ///< decisions above the optimum still counted as converged
  friend bool operator==(const ConvergenceDef&, const ConvergenceDef&) = default;
};

struct BallFindingDef {
  GridDef grid;
  bool agent_random = false;  ///< `agent.start: random`: a random cell centre per episode
  sim::Pose agent_start{-1.0, -0.5, 0.0};
  bool ball_random = false;  ///< `ball.position: random`
  sim::Vec2 ball_position{1.0, 0.5};
  double step_reward = -1.0;   ///< reward of every decision
  double found_reward = 10.0;  ///< reward (instead of step_reward) of the decision that
                               ///< reaches the ball's area
  /// Potential-based shaping (Ng, Harada and Russell 1999): with the potential
  /// Phi(s) = -progress_reward * (cells from the agent's area to the ball's), every decision adds
  /// F = shaping_gamma * Phi(s') - Phi(s), with Phi = 0 once the ball is found (0: off, the
  /// paper's rewards). The optimal policy is unchanged for any gamma.
  double progress_reward = 0.0;
  /// The discount of the shaping term: the learner's `learning.gamma` (set by the world loader).
  double shaping_gamma = 1.0;
  int max_decisions = 5000;    ///< the episode is truncated after this many decisions
  ConvergenceDef convergence;  ///< when the run counts as converged (evaluation only)
  EpochDef epoch;

  friend bool operator==(const BallFindingDef&, const BallFindingDef&) = default;
};

}  // namespace pitch::agents
