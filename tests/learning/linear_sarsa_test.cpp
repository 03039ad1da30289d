// Tile coding and linear SARSA(lambda): one tile per tiling, shared tiles against distance,
// hashed indices inside the table, and the linear learner against tabular SARSA(lambda) (and
// SARSA for lambda = 0) on the windy gridworld, step for step.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <vector>

#include "learning/gridworld.h"
#include "learning/linear_sarsa.h"
#include "learning/rng.h"
#include "learning/table_errors.h"
#include "learning/table_file.h"
#include "learning/tile_coding.h"
#include "learning/trainer.h"
#include "learning/weights_file.h"

namespace pitch::learning {
namespace {

TileCodingSpec one_variable(int tilings, std::uint32_t table, double width = 1.0) {
  TileCodingSpec s;
  s.num_variables = 1;
  s.num_actions = 1;
  s.table_size = table;
  s.groups.push_back({{0}, {width}, tilings, {}});
  return s;
}

TEST(TileCoding, APointActivatesExactlyOneTilePerTiling) {
  TileCodingSpec s;
  s.num_variables = 3;
  s.num_actions = 2;
  s.table_size = 1u << 20;
  s.groups.push_back({{0}, {0.5}, 8, {10}});
  s.groups.push_back({{1, 2}, {0.25, 0.1}, 4, {20, 50}});
  const TileCoder dense(s);
  ASSERT_TRUE(dense.dense());
  EXPECT_EQ(dense.tiles_per_point(), 12);
  // Tiling t of group g owns a contiguous block: each index falls in the block of its tiling.
  const std::uint64_t g0 = 11, g1 = 21 * 51;  // tiles of one tiling (counts + 1 for offsets)
  Rng rng(7);
  std::vector<std::uint32_t> tiles;
  for (int i = 0; i < 200; ++i) {
    const double x[3] = {rng.uniform(0.0, 5.0), rng.uniform(0.0, 5.0), rng.uniform(0.0, 5.0)};
    const int a = static_cast<int>(rng.below(2));
    dense.tiles(x, a, tiles);
    ASSERT_EQ(tiles.size(), 12u);
    const std::uint64_t base = static_cast<std::uint64_t>(a) * (8 * g0 + 4 * g1);
    for (int t = 0; t < 8; ++t) {
      EXPECT_GE(tiles[t], base + t * g0);
      EXPECT_LT(tiles[t], base + (t + 1) * g0);
    }
    for (int t = 0; t < 4; ++t) {
      EXPECT_GE(tiles[8 + t], base + 8 * g0 + t * g1);
      EXPECT_LT(tiles[8 + t], base + 8 * g0 + (t + 1) * g1);
    }
  }
  // Hashed (no counts): still one index per tiling, all distinct for one point.
  s.groups[0].counts.clear();
  const TileCoder hashed(s);
  ASSERT_FALSE(hashed.dense());
  const double x[3] = {1.3, 2.2, 0.7};
  hashed.tiles(x, 1, tiles);
  EXPECT_EQ(tiles.size(), 12u);
  EXPECT_EQ(std::set<std::uint32_t>(tiles.begin(), tiles.end()).size(), 12u);
}

TEST(TileCoding, NeighbouringPointsShareTilesInProportionToTheirDistance) {
  const int n = 32;
  const TileCoder coder(one_variable(n, 1u << 20, 1.0));
  std::vector<std::uint32_t> a, b;
  Rng rng(3);
  for (int i = 0; i < 100; ++i) {
    const double x = rng.uniform(-10.0, 10.0);
    const double d = rng.uniform(0.0, 1.5);
    const double y = x + d;
    coder.tiles(&x, 0, a);
    coder.tiles(&y, 0, b);
    int shared = 0;
    for (int t = 0; t < n; ++t) shared += a[t] == b[t];
    const double expected = std::max(0.0, n * (1.0 - d));
    EXPECT_NEAR(shared, expected, 1.0) << "x " << x << " d " << d;
  }
}

TEST(TileCoding, HashedIndicesStayInsideTheTableAndSpreadOverIt) {
  TileCodingSpec s;
  s.num_variables = 2;
  s.num_actions = 3;
  s.table_size = 997;  // not a power of two
  s.groups.push_back({{0}, {0.1}, 16, {}});
  s.groups.push_back({{0, 1}, {0.3, 0.3}, 8, {}});
  const TileCoder coder(s);
  std::vector<std::uint32_t> tiles;
  std::vector<int> hits(997, 0);
  Rng rng(11);
  for (int i = 0; i < 2000; ++i) {
    const double x[2] = {rng.uniform(-1e4, 1e4), rng.uniform(-1e4, 1e4)};
    coder.tiles(x, static_cast<int>(rng.below(3)), tiles);
    for (std::uint32_t t : tiles) {
      ASSERT_LT(t, 997u);
      ++hits[t];
    }
  }
  // 48000 indices over 997 cells: every cell is hit (a bad hash leaves most of them empty).
  EXPECT_EQ(std::count(hits.begin(), hits.end(), 0), 0);
}

TEST(TileCoding, RefusesBadSpecs) {
  TileCodingSpec s = one_variable(4, 64);
  s.groups[0].widths[0] = 0.0;
  EXPECT_THROW(TileCoder{s}, std::invalid_argument);
  s = one_variable(0, 64);
  EXPECT_THROW(TileCoder{s}, std::invalid_argument);
  s = one_variable(4, 0);
  EXPECT_THROW(TileCoder{s}, std::invalid_argument);
  s = one_variable(4, 64);
  s.groups[0].variables[0] = 1;
  EXPECT_THROW(TileCoder{s}, std::invalid_argument);
  EXPECT_THROW(LinearSarsaLambda(one_variable(1, 8), {.alpha = 0.0}), std::invalid_argument);
  EXPECT_THROW(LinearSarsaLambda(one_variable(1, 8), {.lambda = 1.5}), std::invalid_argument);
}

/// Tabular SARSA(lambda) with replacing traces (Sutton & Barto 1998, figure 7.11, replacing
/// traces), in doubles: the reference the linear learner must reproduce with unit tiles.
class TabularSarsaLambda {
 public:
  TabularSarsaLambda(std::uint32_t states, std::uint32_t actions, double alpha, double gamma,
                     double lambda)
      : actions_(actions),
        alpha_(alpha),
        gamma_(gamma),
        lambda_(lambda),
        q_(states * actions, 0.0),
        e_(states * actions, 0.0) {}
  const double* row(std::uint32_t s) const { return &q_[s * actions_]; }
  void update(std::uint32_t s, std::uint32_t a, double r, std::uint32_t s2, std::uint32_t a2,
              bool terminal) {
    const double next = terminal ? 0.0 : q_[s2 * actions_ + a2];
    const double delta = r + gamma_ * next - q_[s * actions_ + a];
    e_[s * actions_ + a] = 1.0;
    for (std::size_t i = 0; i < q_.size(); ++i) q_[i] += (alpha_ * delta) * e_[i];
    for (double& e : e_) e = terminal ? 0.0 : e * (gamma_ * lambda_);
  }

 private:
  std::uint32_t actions_;
  double alpha_, gamma_, lambda_;
  std::vector<double> q_, e_;
};

/// Plain one-step SARSA in doubles.
class TabularSarsa {
 public:
  TabularSarsa(std::uint32_t states, std::uint32_t actions, double alpha, double gamma)
      : actions_(actions), alpha_(alpha), gamma_(gamma), q_(states * actions, 0.0) {}
  const double* row(std::uint32_t s) const { return &q_[s * actions_]; }
  void update(std::uint32_t s, std::uint32_t a, double r, std::uint32_t s2, std::uint32_t a2,
              bool terminal) {
    double& x = q_[s * actions_ + a];
    const double next = terminal ? 0.0 : q_[s2 * actions_ + a2];
    x += alpha_ * (r + gamma_ * next - x);
  }

 private:
  std::uint32_t actions_;
  double alpha_, gamma_;
  std::vector<double> q_;
};

/// (row, col) of a windy-gridworld state as the linear learner's state variables.
std::vector<double> cell_vars(const Gridworld& g, std::uint32_t s) {
  const Cell c = g.cell_of(s);
  return {static_cast<double>(c.row), static_cast<double>(c.col)};
}

/// Runs the tabular reference and the linear learner side by side, each on its own windy
/// gridworld with its own Rng of the same seed, and checks every action and every value of
/// the visited row agree exactly. Returns the decisions made.
template <class Tabular>
long side_by_side(Tabular& tab, double lambda, int episodes) {
  const double alpha = 0.5, gamma = 0.9, epsilon = 0.1;
  Gridworld g1(windy_gridworld_spec()), g2(windy_gridworld_spec());
  TileCodingSpec spec;
  spec.num_variables = 2;
  spec.num_actions = 4;
  spec.table_size = 7 * 10 * 4;
  spec.groups.push_back({{0, 1}, {1.0, 1.0}, 1, {7, 10}});
  LinearSarsaLambda lin(spec, {.alpha = alpha, .gamma = gamma, .lambda = lambda});
  EXPECT_TRUE(lin.coder().dense());
  Rng r1(42), r2(42);
  std::vector<double> q;
  long decisions = 0;
  for (int ep = 0; ep < episodes; ++ep) {
    lin.begin_episode();
    std::uint32_t s1 = g1.reset(r1), s2 = g2.reset(r2);
    std::uint32_t a1 = epsilon_greedy(tab.row(s1), 4, epsilon, r1);
    std::vector<double> x = cell_vars(g2, s2);
    lin.values(x.data(), q);
    std::uint32_t a2 = epsilon_greedy(q.data(), 4, epsilon, r2);
    for (int t = 0; t < 100000; ++t) {
      ++decisions;
      EXPECT_EQ(s1, s2);
      EXPECT_EQ(a1, a2);
      if (s1 != s2 || a1 != a2) return decisions;
      const Step st1 = g1.step(a1, r1), st2 = g2.step(a2, r2);
      const std::uint32_t n1 = epsilon_greedy(tab.row(st1.next_state), 4, epsilon, r1);
      const std::vector<double> x2 = cell_vars(g2, st2.next_state);
      lin.values(x2.data(), q);
      const std::uint32_t n2 = epsilon_greedy(q.data(), 4, epsilon, r2);
      tab.update(s1, a1, st1.reward, st1.next_state, n1, st1.terminal);
      lin.update(x.data(), static_cast<int>(a2), st2.reward, x2.data(), static_cast<int>(n2),
                 st2.terminal);
      lin.values(x.data(), q);
      for (int a = 0; a < 4; ++a) EXPECT_EQ(q[a], tab.row(s1)[a]) << "episode " << ep;
      if (st1.terminal) break;
      s1 = st1.next_state;
      s2 = st2.next_state;
      a1 = n1;
      a2 = n2;
      x = x2;
    }
  }
  return decisions;
}

TEST(LinearSarsaLambda, UnitTilesEqualTabularSarsaLambdaOnTheWindyGridworld) {
  TabularSarsaLambda tab(70, 4, 0.5, 0.9, 0.8);
  const long decisions = side_by_side(tab, 0.8, 30);
  EXPECT_GT(decisions, 1000);
}

TEST(LinearSarsaLambda, LambdaZeroEqualsSarsa) {
  TabularSarsa tab(70, 4, 0.5, 0.9);
  const long decisions = side_by_side(tab, 0.0, 30);
  EXPECT_GT(decisions, 1000);
}

TEST(LinearSarsaLambda, TracesAreCutAtTheEndOfAnEpisode) {
  LinearSarsaLambda lin(one_variable(4, 256), {.alpha = 0.1, .gamma = 1.0, .lambda = 0.9});
  const double x = 0.3, y = 2.7;
  lin.update(&x, 0, 1.0, &y, 0, false);
  EXPECT_GT(lin.traces().sum(), 0.0);
  lin.update(&y, 0, 1.0, &x, 0, true);
  EXPECT_EQ(lin.traces().sum(), 0.0);
  // One update of a fresh learner moves Q(x) by alpha * delta exactly (the step is shared
  // among the active tiles).
  LinearSarsaLambda fresh(one_variable(4, 256), {.alpha = 0.1, .gamma = 1.0, .lambda = 0.0});
  fresh.update(&x, 0, 2.0, &y, 0, true);
  EXPECT_NEAR(fresh.value(&x, 0), 0.2, 1e-12);
}

// The study's LinearSarsaAgent update by hand: 2 tilings of unit tiles (dense, so the two
// actions' tiles are disjoint), alpha 0.5 (0.25 per tile: alpha per tiling), lambda 0.5, Q0 = 0.
// Decision 1: (x, HoldBall) earns 1 and is followed by (x, Pass): delta 1, each HoldBall tile
// += 0.25 (Q(x, Hold) = 0.5), its traces decay to 0.5. Decision 2: (x, Pass) earns 2, terminal:
// delta 2. The study's rule clears the traces of HoldBall (not chosen in x) first, so only the
// Pass tiles move (+0.5 each: Q(x, Pass) = 1) and Q(x, Hold) stays 0.5; without it HoldBall's
// half traces take 0.25 x 2 x 0.5 more per tile (Q(x, Hold) = 1).
TEST(LinearSarsaLambda, TheStudysTraceRuleClearsTheTracesOfActionsNotChosen) {
  TileCodingSpec spec;
  spec.num_variables = 1;
  spec.num_actions = 2;
  spec.table_size = 64;
  spec.groups.push_back({{0}, {1.0}, 2, {4}});
  const double x = 0.25;
  const auto run = [&](bool clear) {
    LinearSarsaLambda lin(spec, {.alpha = 0.5, .gamma = 1.0, .lambda = 0.5});
    lin.set_clear_unchosen_traces(clear);
    EXPECT_TRUE(lin.coder().dense());
    EXPECT_DOUBLE_EQ(lin.update(&x, 0, 1.0, &x, 1, false), 1.0);
    std::vector<std::uint32_t> hold;
    lin.coder().tiles(&x, 0, hold);
    for (std::uint32_t i : hold) {
      EXPECT_DOUBLE_EQ(lin.weights()[i], 0.25);  // alpha / tilings x delta
      EXPECT_DOUBLE_EQ(lin.traces()[i], 0.5);    // decayed by gamma x lambda
    }
    EXPECT_DOUBLE_EQ(lin.update(&x, 1, 2.0, nullptr, 0, true), 2.0);
    return std::pair{lin.value(&x, 0), lin.value(&x, 1)};
  };
  const auto [hold_cleared, pass_cleared] = run(true);
  EXPECT_DOUBLE_EQ(hold_cleared, 0.5);
  EXPECT_DOUBLE_EQ(pass_cleared, 1.0);
  const auto [hold_kept, pass_kept] = run(false);
  EXPECT_DOUBLE_EQ(hold_kept, 1.0);
  EXPECT_DOUBLE_EQ(pass_kept, 1.0);
}

TEST(LinearSarsaLambda, SemiMarkovDurationsDiscountByGammaToTheDuration) {
  LinearSarsaLambda lin(one_variable(1, 64), {.alpha = 1.0, .gamma = 0.5, .lambda = 0.0});
  const double x = 0.5, y = 5.5;
  lin.update(&y, 0, 8.0, &x, 0, true);  // Q(y) = 8
  const double delta = lin.update(&x, 0, 1.0, &y, 0, false, 3.0);
  EXPECT_DOUBLE_EQ(delta, 1.0 + 0.125 * 8.0);
}

/// The windy gridworld as a feature environment: (row, col) as the state variables.
class GridFeatures : public FeatureEnvironment {
 public:
  GridFeatures() : g_(windy_gridworld_spec()) {}
  int num_variables() const override { return 2; }
  std::uint32_t num_actions() const override { return 4; }
  void reset(Rng& rng, std::span<double> state) override { write(g_.reset(rng), state); }
  FeatureStep step(std::uint32_t action, Rng& rng, std::span<double> next) override {
    const Step st = g_.step(action, rng);
    write(st.next_state, next);
    FeatureStep out;
    out.reward = st.reward;
    out.terminal = st.terminal;
    out.truncated = st.truncated;
    out.success = st.success;
    return out;
  }

 private:
  void write(std::uint32_t s, std::span<double> out) const {
    const Cell c = g_.cell_of(s);
    out[0] = c.row;
    out[1] = c.col;
  }
  Gridworld g_;
};

LearnerConfig linear_config(double lambda) {
  LearnerConfig c;
  c.algo = Algorithm::SarsaLambda;
  c.alpha = Schedule::alpha(0.5);
  c.gamma = 1.0;
  c.lambda = lambda;
  c.epsilon = Schedule::epsilon(0.1);
  return c;
}

TileCodingSpec grid_coding() {
  TileCodingSpec spec;
  spec.num_variables = 2;
  spec.num_actions = 4;
  spec.table_size = 1u << 12;
  spec.groups.push_back({{0, 1}, {1.0, 1.0}, 1, {7, 10}});
  return spec;
}

TEST(LinearTrainer, LearnsTheWindyGridworldThroughTheOneTrainer) {
  Trainer t(
      linear_config(0.8), [] { return std::make_unique<GridFeatures>(); }, grid_coding(), 5);
  EXPECT_TRUE(t.linear());
  EXPECT_EQ(t.num_entities(), 1);
  EXPECT_EQ(t.num_tables(), 0);
  std::uint64_t first = 0, last = 0;
  for (int e = 0; e < 200; ++e) {
    const EpisodeRecord r = t.run_episode();
    EXPECT_TRUE(r.success);
    if (e < 5) first += r.steps;
    if (e >= 180) last += r.steps;
  }
  // The optimum is 15 moves; epsilon 0.1 exploration adds a few.
  EXPECT_LT(static_cast<double>(last) / 20, 30.0);
  EXPECT_GT(static_cast<double>(first) / 5, 100.0);
  EXPECT_EQ(t.linear_learner().traces().sum(), 0.0);  // cut at the episode end
}

TEST(LinearTrainer, SameSeedIsBitIdenticalAndOtherSeedsDiffer) {
  const auto run = [](std::uint64_t seed) {
    Trainer t(
        linear_config(0.5), [] { return std::make_unique<GridFeatures>(); }, grid_coding(), seed);
    std::vector<std::uint64_t> steps;
    for (int e = 0; e < 20; ++e) steps.push_back(t.run_episode().steps);
    return std::make_pair(steps, t.linear_learner().weights());
  };
  const auto a = run(1), b = run(1), c = run(2);
  EXPECT_EQ(a.first, b.first);
  EXPECT_TRUE(a.second == b.second);
  EXPECT_NE(a.first, c.first);
}

TEST(LinearTrainer, RefusesATabularAlgorithmAndAMismatchedCoding) {
  const auto grid = [] { return std::make_unique<GridFeatures>(); };
  LearnerConfig sarsa = linear_config(0.0);
  sarsa.algo = Algorithm::Sarsa;
  EXPECT_THROW(Trainer(sarsa, grid, grid_coding(), 1), std::invalid_argument);
  TileCodingSpec wrong = grid_coding();
  wrong.num_actions = 5;
  EXPECT_THROW(Trainer(linear_config(0.0), grid, wrong, 1), std::invalid_argument);
  LearnerConfig bad = linear_config(1.5);
  EXPECT_THROW(Trainer(bad, grid, grid_coding(), 1), std::invalid_argument);
}

TEST(WeightsFile, RoundTripsAndRefusesAnotherCoding) {
  const auto dir = std::filesystem::temp_directory_path() / "pitch_weights_test";
  std::filesystem::create_directories(dir);
  LinearSarsaLambda a(one_variable(4, 256), {.alpha = 0.1, .lambda = 0.5});
  const double x = 0.3, y = 2.7;
  a.update(&x, 0, 1.5, &y, 0, false);
  a.update(&y, 0, 2.0, &x, 0, true);
  save_weights(dir / "w.lweights", a, 0xabcdef);
  LinearSarsaLambda b(one_variable(4, 256), {});
  EXPECT_EQ(load_weights(dir / "w.lweights", b), 0xabcdefu);
  EXPECT_TRUE(a.weights() == b.weights());
  LinearSarsaLambda other(one_variable(4, 512), {});
  EXPECT_THROW(load_weights(dir / "w.lweights", other), TableFileError);
  EXPECT_THROW(load_weights(dir / "missing.lweights", b), TableFileError);
  std::filesystem::remove_all(dir);
}

/// The bytes of a file.
std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Writes `bytes` to `p`, with the FNV-1a checksum of all but the last 8 bytes put right.
void put_with_checksum(const std::filesystem::path& p, std::string bytes) {
  const std::uint64_t sum = fnv1a64(bytes.data(), bytes.size() - 8);
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, 8);
  std::ofstream(p, std::ios::binary) << bytes;
}

/// Expects load_weights to throw TableFileError naming `p` with `fragment`, `into` unchanged.
void expect_refused(const std::filesystem::path& p, const std::string& fragment) {
  LinearSarsaLambda into(one_variable(4, 256), {});
  into.weights().setConstant(7.0);
  try {
    (void)load_weights(p, into);
    ADD_FAILURE() << "loaded; expected: " << fragment;
  } catch (const TableFileError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
  EXPECT_TRUE((into.weights().array() == 7.0).all()) << "weights changed by a refused file";
}

TEST(WeightsFile, RefusesCorruptNonFiniteOldAndSpecialFiles) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("pitch_weights_bad_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  LinearSarsaLambda a(one_variable(4, 256), {.alpha = 0.1, .lambda = 0.5});
  const double x = 0.3, y = 2.7;
  a.update(&x, 0, 1.5, &y, 0, false);
  save_weights(dir / "w.lweights", a, 1);
  const std::string good = bytes_of(dir / "w.lweights");
  ASSERT_EQ(good.size(), 32u + 256 * 8 + 8);
  EXPECT_EQ(good.substr(0, 8), "PITCHLW2");

  std::string flipped = good;
  flipped[100] ^= 1;  // one bit of a weight
  std::ofstream(dir / "flipped.lweights", std::ios::binary) << flipped;
  expect_refused(dir / "flipped.lweights", "checksum mismatch");

  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    std::string b = good;
    std::memcpy(b.data() + 32 + 8 * 5, &bad, 8);
    put_with_checksum(dir / "nonfinite.lweights", b);
    expect_refused(dir / "nonfinite.lweights", "weight 5 is not a finite number");
  }

  std::string v1 = good.substr(0, good.size() - 8);  // version 1: no checksum
  v1[7] = '1';
  std::ofstream(dir / "v1.lweights", std::ios::binary) << v1;
  expect_refused(dir / "v1.lweights", "weights format version 1");

  std::ofstream(dir / "long.lweights", std::ios::binary) << good << std::string(8, 'x');
  expect_refused(dir / "long.lweights", "more than the");
  std::ofstream(dir / "short.lweights", std::ios::binary) << good.substr(0, good.size() - 1);
  expect_refused(dir / "short.lweights", "bytes, expected");

  std::filesystem::create_directories(dir / "dir.lweights");
  expect_refused(dir / "dir.lweights", "is a directory");
  ASSERT_EQ(::mkfifo((dir / "fifo.lweights").c_str(), 0644), 0);
  expect_refused(dir / "fifo.lweights", "a FIFO");  // refused, not a blocked open
  std::filesystem::create_symlink("/dev/zero", dir / "zero.lweights");
  expect_refused(dir / "zero.lweights", "character device");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pitch::learning
