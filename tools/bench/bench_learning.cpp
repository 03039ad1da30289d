// pitch::learning benchmarks: tabular update and action-selection rates on the ball-finding
// table (1602 x 1602 states x 5 actions, 51 MB), table file save/load, a textbook trainer.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "learning/gridworld.h"
#include "learning/policy.h"
#include "learning/q_table.h"
#include "learning/rng.h"
#include "learning/table_file.h"
#include "learning/trainer.h"
#include "learning/updates.h"

namespace {

using namespace pitch::learning;

constexpr std::uint32_t kAreas = 1602;  // 40 x 40 cells + 2 goals
constexpr std::uint32_t kGrid = 40;
constexpr std::uint32_t kStates = kAreas * kAreas;
constexpr std::uint32_t kActions = 5;
constexpr std::size_t kTrace = 1 << 20;  // pre-generated transitions, replayed

/// The shared 51 MB table (built once; benchmarks only read/update it).
QTable& big_table() {
  static QTable q(kStates, kActions);
  return q;
}

/// States of an agent walking cell to cell on the 40 x 40 grid (stay/up/down/left/right, walls
/// keep it in place) toward a resting ball, as in ball finding: state = agent*1602 + ball.
std::vector<std::uint32_t> local_states(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::uint32_t ar = 20, ac = 20;
  const std::uint32_t br = 10, bc = 30;
  std::vector<std::uint32_t> out(n);
  auto move = [&rng](std::uint32_t& r, std::uint32_t& c) {
    switch (rng.below(5)) {
      case 1:
        r = r > 0 ? r - 1 : r;
        break;
      case 2:
        r = r + 1 < kGrid ? r + 1 : r;
        break;
      case 3:
        c = c > 0 ? c - 1 : c;
        break;
      case 4:
        c = c + 1 < kGrid ? c + 1 : c;
        break;
      default:
        break;
    }
  };
  for (std::size_t i = 0; i < n; ++i) {
    move(ar, ac);
    out[i] = (ar * kGrid + ac) * kAreas + (br * kGrid + bc);
  }
  return out;
}

std::vector<std::uint32_t> random_states(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::uint32_t> out(n);
  for (auto& s : out) s = rng.below(kStates);
  return out;
}

std::vector<std::uint32_t> random_actions(std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<std::uint32_t> out(n);
  for (auto& a : out) a = rng.below(kActions);
  return out;
}

/// SARSA updates along a pre-generated trace (s_i, a_i) -> (s_{i+1}, a_{i+1}).
void run_sarsa(benchmark::State& state, const std::vector<std::uint32_t>& states) {
  QTable& q = big_table();
  const std::vector<std::uint32_t> actions = random_actions(kTrace + 1, 2);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sarsa_update(q, states[i], actions[i], -1.0, states[i + 1],
                                          actions[i + 1], 0.1, 0.99, false));
    if (++i == kTrace) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_SarsaUpdateLocal(benchmark::State& state) {
  const std::vector<std::uint32_t> states = local_states(kTrace + 1, 1);
  run_sarsa(state, states);
}
BENCHMARK(BM_SarsaUpdateLocal);

void BM_SarsaUpdateRandom(benchmark::State& state) {
  const std::vector<std::uint32_t> states = random_states(kTrace + 1, 1);
  run_sarsa(state, states);
}
BENCHMARK(BM_SarsaUpdateRandom);

void BM_QLearningUpdateLocal(benchmark::State& state) {
  QTable& q = big_table();
  const std::vector<std::uint32_t> states = local_states(kTrace + 1, 1);
  const std::vector<std::uint32_t> actions = random_actions(kTrace + 1, 2);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        q_learning_update(q, states[i], actions[i], -1.0, states[i + 1], 0.1, 0.99, false));
    if (++i == kTrace) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_QLearningUpdateLocal);

/// A table of distinct random values, like a trained one (few exact ties).
const QTable& trained_table() {
  static const QTable q = [] {
    QTable t(kStates, kActions);
    Rng rng(9);
    for (std::size_t i = 0; i < t.size(); ++i)
      t.data()[i] = static_cast<float>(rng.uniform(-10, 0));
    return t;
  }();
  return q;
}

void run_epsilon_greedy(benchmark::State& state, const QTable& q) {
  const std::vector<std::uint32_t> states = local_states(kTrace, 3);
  EpsilonGreedyPolicy policy(q, 0.1);
  Rng rng(4);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(policy.action(states[i], rng));
    if (++i == kTrace) i = 0;
  }
  state.SetItemsProcessed(state.iterations());
}

/// Epsilon 0.1 on a trained-like table, states walking locally.
void BM_EpsilonGreedy(benchmark::State& state) {
  run_epsilon_greedy(state, trained_table());
}
BENCHMARK(BM_EpsilonGreedy);

/// The same on a fresh all-zero table: every greedy choice is a 5-way random tie.
void BM_EpsilonGreedyAllTies(benchmark::State& state) {
  static const QTable zeros(kStates, kActions);
  run_epsilon_greedy(state, zeros);
}
BENCHMARK(BM_EpsilonGreedyAllTies);

std::filesystem::path bench_file() {
  return std::filesystem::temp_directory_path() /
         ("pitch_bench_" + std::to_string(::getpid()) + ".qtable");
}

void BM_TableSave(benchmark::State& state) {
  const QTable& q = big_table();
  const auto path = bench_file();
  TableInfo info;
  for (auto _ : state) save_table(path, q, info);
  std::filesystem::remove(path);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(q.memory_bytes()));
}
BENCHMARK(BM_TableSave)->Unit(benchmark::kMillisecond);

void BM_TableLoad(benchmark::State& state) {
  const QTable& q = big_table();
  const auto path = bench_file();
  save_table(path, q, TableInfo{});
  for (auto _ : state) {
    QTable loaded = load_q_table(path, kStates, kActions);
    benchmark::DoNotOptimize(loaded.data());
  }
  std::filesystem::remove(path);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(q.memory_bytes()));
}
BENCHMARK(BM_TableLoad)->Unit(benchmark::kMillisecond);

/// Whole training loop (Gridworld environment, virtual step, SARSA): decisions per second.
void BM_TrainerWindyGridworld(benchmark::State& state) {
  LearnerConfig c;
  c.gamma = 1.0;  // the book's undiscounted windy gridworld (LearnerConfig's default is 0.99)
  c.alpha = Schedule::alpha(0.5);
  c.epsilon = Schedule::epsilon(0.1);
  Trainer t(
      c, [] { return std::make_unique<Gridworld>(windy_gridworld_spec()); }, 1);
  t.train(200);  // past the long first episodes
  const std::uint64_t before = t.total_steps();
  for (auto _ : state) benchmark::DoNotOptimize(t.run_episode().steps);
  state.SetItemsProcessed(static_cast<std::int64_t>(t.total_steps() - before));
}
BENCHMARK(BM_TrainerWindyGridworld);

}  // namespace
