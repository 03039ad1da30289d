// pitch::agents shooting evaluation: the goal rate of a policy over K seeded placements. The
// placements depend only on the seed, so greedy, random and scripted policies face the same ones.
#pragma once

#include <cstdint>

#include "agents/shoot.h"
#include "learning/rollout.h"

namespace pitch::agents {

/// Which attacker plays the evaluation episodes.
enum class ShooterPolicy { kGreedy, kRandom, kScripted };

/// Figures of one evaluation: the one type of a policy's shooting evaluation (summary.json's
/// eval_<policy>, runs::ShootResult).
struct ShootEvaluation {
  std::uint64_t episodes = 0;
  std::uint64_t goals = 0;
  std::uint64_t saves = 0;
  std::uint64_t timeouts = 0;
  double goal_rate = 0.0;  ///< summary.json's goal_rate_<policy>
  double mean_shots = 0.0;
  double mean_time_to_goal = 0.0;  ///< over the scoring episodes (0 if none)
  bool operator==(const ShootEvaluation&) const = default;
};

/// Plays `episodes` episodes in `env`; episode i is placed from derive_seed(seed, i) and the
/// policy's own draws (greedy ties, random actions) come from derive_seed(seed, episodes + i).
/// `q` is read only for kGreedy (it must match the environment's dimensions).
ShootEvaluation evaluate_shooter(ShootEnv& env, ShooterPolicy policy, const learning::AnyQTable* q,
                                 int episodes, std::uint64_t seed);

}  // namespace pitch::agents
