// pitch::agents single-agent confrontation definition (the paper's section 4.2.1): one learning
// attacker (home robot 0) against a scripted goalkeeper (away robot 0). Plain data filled from
// a world file's `experiment:` section (kind: shoot) by worlds/.
#pragma once

#include "agents/ball_finding_def.h"
#include "agents/goalkeeper.h"
#include "agents/possession_state.h"
#include "agents/shoot_actions.h"

namespace pitch::agents {

/// Rewards per event (each logged as its own metrics column).
struct ShootRewards {
  double goal = 10.0;     ///< the ball went into the keeper's goal (terminal)
  double save = -5.0;     ///< the keeper controls the ball (terminal)
  double lost = -1.0;     ///< the attacker had the ball at the start of a decision, not at its end
  double timeout = -2.0;  ///< max_decisions reached (truncated)
  double step = -0.1;     ///< every decision

  friend bool operator==(const ShootRewards&, const ShootRewards&) = default;
};

/// Where episodes start: the ball uniformly in [x_min, x_max] x [y_min, y_max], the attacker
/// behind it facing the goal centre, touching it; the keeper on its line at the ball's y.
struct ShootPlacement {
  double x_min = 0.3, x_max = 1.5;
  double y_min = -0.9, y_max = 0.9;

  friend bool operator==(const ShootPlacement&, const ShootPlacement&) = default;
};

/// The shooting experiment.
struct ShootDef {
  GridDef grid{10, 10};  ///< the ball-finding grid used while the attacker has no ball
  EpochDef epoch{0.3, 1.5, 0.1};
  PossessionBuckets buckets;
  GoalkeeperDef keeper;
  BallActionDef actions;
  ShootRewards rewards;
  ShootPlacement placement;
  int max_decisions = 30;
  double shot_aim = 0.06;  ///< shots aim this far inside a post (and 5 cm behind the line), m
  int eval_episodes = 50;  ///< K placements of the greedy / random / scripted evaluation

  friend bool operator==(const ShootDef&, const ShootDef&) = default;
};

}  // namespace pitch::agents
