// Keepaway 3 v 2 throughput, in the earlier and in the study's setting: one decision of the keeper
// with the ball = the physics until the next decision (fixed keeper and taker policies, HoldBall /
// PassBall by the kicker), the 13 state variables, epsilon-greedy over the tile-coded values and
// one SARSA(lambda) update of the Eigen weight and trace vectors.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "agents/keepaway.h"
#include "learning/linear_sarsa.h"
#include "learning/rng.h"

namespace {

using pitch::agents::KeepawayDef;
using pitch::agents::KeepawayEnv;

void run_decisions(benchmark::State& state, const KeepawayDef& def,
                   const pitch::learning::LinearSarsaParams& params) {
  pitch::sim::WorldDef world;
  world.ball.restitution = 0.1;
  pitch::agents::keepaway_kickoff(world, def);
  KeepawayEnv env(world, def);
  pitch::learning::LinearSarsaLambda learner(pitch::agents::keepaway_tile_coding(def), params);
  pitch::learning::Rng rng(1);
  const auto n = static_cast<std::size_t>(env.num_variables());
  std::vector<double> s(n), s2(n), q;
  env.reset(rng, s);
  learner.values(s.data(), q);
  std::uint32_t a = pitch::learning::epsilon_greedy(q.data(), 3, 0.01, rng);
  const std::uint64_t steps_before = env.total_physics_steps();
  double simulated = 0.0;
  std::uint64_t episodes = 0;
  for (auto _ : state) {
    const pitch::learning::FeatureStep st = env.step(a, rng, s2);
    simulated += st.duration;
    if (st.terminal || st.truncated) {
      if (st.terminal) learner.update(s.data(), static_cast<int>(a), st.reward, nullptr, 0, true);
      learner.begin_episode();
      env.reset(rng, s);
      learner.values(s.data(), q);
      a = pitch::learning::epsilon_greedy(q.data(), 3, 0.01, rng);
      ++episodes;
      continue;
    }
    learner.values(s2.data(), q);
    const std::uint32_t a2 = pitch::learning::epsilon_greedy(q.data(), 3, 0.01, rng);
    learner.update(s.data(), static_cast<int>(a), st.reward, s2.data(), static_cast<int>(a2), false,
                   st.duration);
    s.swap(s2);
    a = a2;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["physics_steps_per_decision"] =
      benchmark::Counter(static_cast<double>(env.total_physics_steps() - steps_before),
                         benchmark::Counter::kAvgIterations);
  state.counters["simulated_s_per_decision"] =
      benchmark::Counter(simulated, benchmark::Counter::kAvgIterations);
  // Simulated seconds per wall second (the real-time factor), from the decisions' durations.
  state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["episodes"] = static_cast<double>(episodes);
}

// The earlier shipped setting (worlds/keepaway_3v2_fast.yaml): fast keepers, one shared
// learner, lambda 0.9, optimistic values.
void BM_KeepawayDecision3v2(benchmark::State& state) {
  run_decisions(state, KeepawayDef{},
                {.alpha = 0.125, .gamma = 1.0, .lambda = 0.9, .initial_value = 10.0});
}
BENCHMARK(BM_KeepawayDecision3v2)->MinTime(2.0);

// The study's setting: equal speeds, random placement, actuator and kick noise, one learner per
// keeper, lambda 0 with the study's trace rule, weights from 0; with the given pass.
void run_study(benchmark::State& state, pitch::agents::KeepawayPassStyle pass) {
  KeepawayDef def;
  def.keeper_speed = def.taker_speed = 0.6;
  def.start = pitch::agents::KeepawayStart::kRandom;
  def.actuator_noise = 0.1;
  def.kick_noise = 0.05;
  def.per_keeper = true;
  def.pass = pass;
  run_decisions(state, def,
                {.alpha = 0.125, .gamma = 1.0, .lambda = 0.0, .clear_unchosen_traces = true});
}

// The study's setting with the walk-round pass (worlds/keepaway_3v2_walkround.yaml).
void BM_KeepawayDecision3v2Study(benchmark::State& state) {
  run_study(state, pitch::agents::KeepawayPassStyle::kWalkRound);
}
BENCHMARK(BM_KeepawayDecision3v2Study)->MinTime(2.0);

// The study's setting with the dribbler pass: the shipped worlds/keepaway_3v2.yaml.
void BM_KeepawayDecision3v2StudyDribbler(benchmark::State& state) {
  run_study(state, pitch::agents::KeepawayPassStyle::kDribbler);
}
BENCHMARK(BM_KeepawayDecision3v2StudyDribbler)->MinTime(2.0);

}  // namespace
