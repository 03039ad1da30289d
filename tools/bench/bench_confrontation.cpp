// Team play speed: one decision epoch of a 2v2 confrontation in which all four robots learn
// (head to head, both teams optimized SARSA): physics of the whole epoch, observations, SARSA
// updates and the sharing of every transition with the teammate. Items are physics steps, so the
// rate compares with BM_RawBox2D/4.
#include <benchmark/benchmark.h>

#include "agents/team_trainer.h"

namespace {

void BM_ConfrontationDecision2v2(benchmark::State& state) {
  pitch::sim::WorldDef w;
  w.ball.restitution = 0.1;
  w.referee.possession_gap = 0.03;
  w.teams[0].robots.emplace_back();
  w.teams[1].robots.emplace_back();
  w.teams[0].robots[0].kicker.enabled = true;
  w.teams[1].robots[0].kicker.enabled = true;
  pitch::agents::ConfrontationDef def;
  def.opponent_learns = true;
  pitch::agents::ConfrontationEnv env(w, def);
  pitch::agents::TeamLearnerConfig config;
  config.share = {true, true};
  pitch::agents::TeamTrainer trainer(env, config, 1);
  std::int64_t epochs = 0;
  std::uint64_t steps = 0;
  for (auto _ : state) {
    trainer.step_epoch();  // every epoch runs epoch_steps() physics steps (no faults here)
    steps += static_cast<std::uint64_t>(env.epoch_steps());
    ++epochs;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(steps));
  state.counters["physics_steps_per_epoch"] =
      epochs ? static_cast<double>(steps) / static_cast<double>(epochs) : 0.0;
}

}  // namespace

BENCHMARK(BM_ConfrontationDecision2v2);
