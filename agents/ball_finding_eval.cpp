#include "agents/ball_finding_eval.h"

#include <stdexcept>
#include <variant>

#include "learning/seed_streams.h"

namespace pitch::agents {

GreedyEvaluation evaluate_greedy(BallFindingEnv& env, const learning::AnyQTable& q,
                                 learning::Rng& rng, std::size_t max_steps) {
  const bool fits = std::visit(
      [&](const auto& t) {
        return t.num_states() == env.num_states() && t.num_actions() == env.num_actions();
      },
      q);
  if (!fits)
    throw std::invalid_argument(
        "pitch::agents::evaluate_greedy: the Q table's dimensions differ from the environment's");
  if (max_steps == 0) max_steps = static_cast<std::size_t>(env.def().max_decisions);
  GreedyEvaluation out;
  out.rollout = learning::greedy_rollout(env, q, max_steps, rng);
  const BallFindingEpisode& ep = env.episode();
  out.optimal_steps = ep.optimal_steps;
  out.steps = static_cast<int>(out.rollout.steps());
  out.success = out.rollout.success;
  out.optimal = out.success && out.steps == out.optimal_steps;
  out.physics_steps = ep.physics_steps;
  out.epoch_success_share =
      ep.moves == 0 ? 1.0 : static_cast<double>(ep.moves_reached) / static_cast<double>(ep.moves);
  out.area_path = env.area_path();
  out.ball_area_path = env.ball_area_path();
  out.agent_path = env.agent_path();
  out.ball_path = env.ball_path();
  return out;
}

std::vector<GreedyEvaluation> evaluate_greedy_placements(
    const sim::WorldDef& world, const BallFindingDef& def, const learning::AnyQTable& q,
    int placements, std::uint64_t seed, std::size_t max_steps, const std::function<bool()>& stop) {
  BallFindingDef random = def;
  random.agent_random = true;
  random.ball_random = true;
  BallFindingEnv env(world, random);
  std::vector<GreedyEvaluation> out;
  for (int i = 0; i < placements; ++i) {
    if (stop && stop()) break;
    learning::Rng rng(
        learning::derive_seed(seed, learning::kFirstEpisodeStream + static_cast<std::uint64_t>(i)));
    out.push_back(evaluate_greedy(env, q, rng, max_steps));
  }
  return out;
}

GreedySummary summarize(const std::vector<GreedyEvaluation>& runs) {
  GreedySummary s;
  s.runs = runs.size();
  if (runs.empty()) return s;
  int found = 0, optimal = 0;
  double excess = 0.0;
  for (const GreedyEvaluation& r : runs) {
    s.mean_steps += r.steps;
    s.mean_optimal_steps += r.optimal_steps;
    if (r.success) {
      ++found;
      excess += r.steps - r.optimal_steps;
    }
    if (r.optimal) ++optimal;
  }
  const double n = static_cast<double>(runs.size());
  s.success_rate = found / n;
  s.optimal_rate = optimal / n;
  s.mean_steps /= n;
  s.mean_optimal_steps /= n;
  s.mean_excess_steps = found > 0 ? excess / found : 0.0;
  return s;
}

}  // namespace pitch::agents
