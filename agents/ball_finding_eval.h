// pitch::agents ball-finding evaluation: the greedy policy of a learned Q table, followed from
// the experiment's start (or from K seeded random placements), against the optimum.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "agents/ball_finding.h"
#include "learning/rng.h"
#include "learning/rollout.h"

namespace pitch::agents {

/// One greedy episode: the decisions against the optimum, and both paths for drawing.
struct GreedyEvaluation {
  learning::Rollout rollout;  ///< states, actions, total reward
  int optimal_steps = 0;      ///< Manhattan distance of the start areas
  int steps = 0;              ///< decisions taken
  bool success = false;       ///< the ball's area was reached
  bool optimal = false;       ///< success in exactly optimal_steps decisions
  std::uint64_t physics_steps = 0;
  double epoch_success_share = 1.0;  ///< movement epochs that reached their target
  std::vector<int> area_path;        ///< agent area at the start and after every decision
  std::vector<int> ball_area_path;   ///< ball area at the same instants
  std::vector<sim::Pose>
      agent_path;                    ///< the physical agent trajectory (BallFindingEnv::agent_path)
  std::vector<sim::Vec2> ball_path;  ///< the physical ball trajectory
};

/// Figures over several greedy episodes: the one type of a placements summary (summary.json's
/// and eval.json's `placements`, runs::BallFindingResult::placements).
struct GreedySummary {
  std::uint64_t runs = 0;
  double success_rate = 0.0;        ///< share of runs that found the ball
  double optimal_rate = 0.0;        ///< share of runs that found it in the optimal number of steps
  double mean_steps = 0.0;          ///< mean decisions
  double mean_optimal_steps = 0.0;  ///< mean optimal_steps
  /// Mean (steps - optimal_steps) over successful runs (0 if none).
  double mean_excess_steps = 0.0;
  bool operator==(const GreedySummary&) const = default;
};

/// Resets env with rng and follows q's greedy policy (ties broken by rng) for at most
/// max_steps decisions (0: the env's max_decisions), stopping at the first revisit of a state
/// (a loop); std::invalid_argument if q's dimensions are not env's.
GreedyEvaluation evaluate_greedy(BallFindingEnv& env, const learning::AnyQTable& q,
                                 learning::Rng& rng, std::size_t max_steps = 0);

/// Greedy episodes from `placements` random placements (agent and ball both random, whatever
/// def says); placement i is drawn from Rng(derive_seed(seed, i)). `stop`, when given, is asked
/// before every placement: once it says true the evaluation ends early with the placements
/// done so far (a stop request during a long evaluation).
std::vector<GreedyEvaluation> evaluate_greedy_placements(
    const sim::WorldDef& world, const BallFindingDef& def, const learning::AnyQTable& q,
    int placements, std::uint64_t seed, std::size_t max_steps = 0,
    const std::function<bool()>& stop = nullptr);

/// The summary of a set of evaluations.
GreedySummary summarize(const std::vector<GreedyEvaluation>& runs);

}  // namespace pitch::agents
