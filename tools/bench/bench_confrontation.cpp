// Team play speed: one decision epoch of a 2v2 confrontation in which all four robots learn
// (head to head, both teams optimized SARSA): physics of the whole epoch, observations, SARSA
// updates and the sharing of every transition with the teammate. Items are physics steps, so the
// rate compares with BM_RawBox2D/4.
#include <benchmark/benchmark.h>

#include "agents/confrontation.h"
#include "learning/trainer.h"

namespace {

// state.range(0) = 1: every robot has a dribbler, the contest-by-dribbler rule and the
// with-ball actions on it (issue 24); 2: the same with the shipped learner, linear SARSA over
// tile-coded team features (one shared learner per team, agents/team_features.h) instead of
// optimized SARSA's tables; 0: the world as before.
void BM_ConfrontationDecision2v2(benchmark::State& state) {
  const bool dribbler = state.range(0) != 0;
  const bool linear = state.range(0) == 2;
  pitch::sim::WorldDef w;
  w.ball.restitution = 0.1;
  w.referee.possession_gap = 0.03;
  w.teams[0].robots.emplace_back();
  w.teams[1].robots.emplace_back();
  w.teams[0].robots[0].kicker.enabled = true;
  w.teams[1].robots[0].kicker.enabled = true;
  w.teams[0].robots[0].dribbler.enabled = dribbler;
  w.teams[1].robots[0].dribbler.enabled = dribbler;
  w.referee.contest_by_dribbler = dribbler;
  pitch::agents::ConfrontationDef def;
  def.opponent_learns = true;
  pitch::learning::LearnerConfig config;
  config.algo = pitch::learning::Algorithm::OptimizedSarsa;
  config.alpha = pitch::learning::Schedule::alpha(0.2);
  config.gamma = 0.95;
  config.epsilon = pitch::learning::Schedule::epsilon(0.1);
  if (linear) {
    config.algo = pitch::learning::Algorithm::SarsaLambda;
    config.opponent_algo = pitch::learning::Algorithm::SarsaLambda;
    def.guard = true;
  }
  const pitch::learning::MultiAgentFactory factory(
      [w, def] { return std::make_unique<pitch::agents::ConfrontationEnv>(w, def); });
  const auto trainer_ptr = linear ? std::make_unique<pitch::learning::Trainer>(
                                        config, factory,
                                        pitch::agents::team_tile_coding(
                                            def.team_size, pitch::agents::kTeamActions, def.tiles),
                                        true, 1)
                                  : std::make_unique<pitch::learning::Trainer>(config, factory, 1);
  pitch::learning::Trainer& trainer = *trainer_ptr;
  const auto& env = static_cast<pitch::agents::ConfrontationEnv&>(trainer.multi_environment());
  std::int64_t epochs = 0;
  std::uint64_t steps = 0;
  for (auto _ : state) {
    trainer.run_episode();  // the one training loop, a whole episode of decision epochs
    steps += env.episode().physics_steps;
    epochs += static_cast<std::int64_t>(env.episode().decisions);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(steps));
  state.counters["physics_steps_per_epoch"] =
      epochs ? static_cast<double>(steps) / static_cast<double>(epochs) : 0.0;
}

}  // namespace

BENCHMARK(BM_ConfrontationDecision2v2)->Arg(0)->Arg(1)->Arg(2);
