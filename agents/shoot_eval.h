// pitch::agents shooting evaluation: the goal rate of a policy over K seeded placements. The
// placements depend only on the seed, so greedy, random and scripted policies face the same ones.
#pragma once

#include <cstdint>

#include "agents/shoot.h"
#include "learning/rollout.h"

namespace pitch::agents {

/// Which attacker plays the evaluation episodes.
enum class ShooterPolicy { kGreedy, kRandom, kScripted };

/// Figures of one evaluation.
struct ShootEvaluation {
  int episodes = 0;
  int goals = 0;
  int saves = 0;
  int timeouts = 0;
  double goal_rate = 0.0;
  double mean_shots = 0.0;
  double mean_time_to_goal = 0.0;  ///< over the scoring episodes (0 if none)
};

/// Plays `episodes` episodes in `env`; episode i is placed from derive_seed(seed, i) and the
/// policy's own draws (greedy ties, random actions) come from derive_seed(seed, episodes + i).
/// `q` is read only for kGreedy (it must match the environment's dimensions).
ShootEvaluation evaluate_shooter(ShootEnv& env, ShooterPolicy policy, const learning::AnyQTable* q,
                                 int episodes, std::uint64_t seed);

}  // namespace pitch::agents
