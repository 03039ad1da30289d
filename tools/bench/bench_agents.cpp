// Ball-finding throughput: whole decision epochs on the 1602 world (drive controller, the
// physics steps of the macro-action, observation, SARSA update on the 2,566,404 x 5 table).
#include <benchmark/benchmark.h>

#include <cstdint>

#include "agents/ball_finding.h"
#include "learning/policy.h"
#include "learning/q_table.h"
#include "learning/rng.h"
#include "learning/updates.h"

namespace {

using pitch::agents::BallFindingDef;
using pitch::agents::BallFindingEnv;

// One iteration = one decision of epsilon-greedy SARSA (alpha 0.5, gamma 0.99, epsilon 0.1);
// random agent and ball placements, a new episode whenever one ends (its reset is counted).
// record_every is the range argument: 1 records every physics step, 0 only decision ends.
void BM_BallFindingDecision(benchmark::State& state) {
  pitch::sim::WorldDef world;
  world.teams[0].robots.emplace_back();
  BallFindingDef def;
  def.grid = {40, 40};
  def.agent_random = true;
  def.ball_random = true;
  BallFindingEnv env(world, def, static_cast<int>(state.range(0)));
  pitch::learning::QTable q(env.num_states(), env.num_actions());
  pitch::learning::EpsilonGreedyPolicy<pitch::learning::QTable> policy(q, 0.1);
  pitch::learning::Rng rng(1);
  std::uint32_t s = env.reset(rng);
  std::uint32_t a = policy.action(s, rng);
  const std::uint64_t steps_before = env.total_physics_steps();
  std::uint64_t episodes = 0;
  for (auto _ : state) {
    const pitch::learning::Step st = env.step(a, rng);
    const std::uint32_t a2 = st.terminal ? 0 : policy.action(st.next_state, rng);
    pitch::learning::sarsa_update(q, s, a, st.reward, st.next_state, a2, 0.5, 0.99, st.terminal);
    if (st.terminal || st.truncated) {
      s = env.reset(rng);
      a = policy.action(s, rng);
      ++episodes;
    } else {
      s = st.next_state;
      a = a2;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["physics_steps_per_decision"] =
      benchmark::Counter(static_cast<double>(env.total_physics_steps() - steps_before),
                         benchmark::Counter::kAvgIterations);
  state.counters["episodes"] = static_cast<double>(episodes);
}
BENCHMARK(BM_BallFindingDecision)->Arg(1)->Arg(0)->MinTime(2.0);

}  // namespace
