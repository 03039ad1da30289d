// pitch::learning linear SARSA(lambda): action values as sums of tile weights (TileCoder), one
// update per decision with replacing eligibility traces, weights and traces as Eigen vectors.
// The learner owns its weights; traces are cut at every episode end. With one tiling of unit
// tiles it is tabular SARSA(lambda); with lambda = 0 it is SARSA. Decisions of a semi-Markov
// task (keepaway) pass the time they lasted as the discount exponent (gamma^tau).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "learning/rng.h"
#include "learning/tile_coding.h"

namespace pitch::learning {

/// Hyperparameters of LinearSarsaLambda.
struct LinearSarsaParams {
  double alpha = 0.125;        ///< step size per decision, divided among the active tiles
  double gamma = 1.0;          ///< discount per unit of the decision's duration, in [0, 1]
  double lambda = 0.0;         ///< trace decay, in [0, 1]
  double initial_value = 0.0;  ///< initial Q of every (s, a): each weight is this / tiles
  /// Round every weight an update changes to float (computing in double as before): the
  /// precision of the project's Q tables, so that unit tiles over a tabular world hold exactly
  /// the float table SARSA would (lambda = 0: bit for bit) and their table file is the weights.
  bool float_weights = false;
  /// The trace rule of the study's LinearSarsaAgent (Stone, Sutton and Kuhlmann 2005): before
  /// the chosen action's tiles get trace 1, the traces of the tiles of every other action in
  /// the same state are cleared (set to 0), so that only the action taken is credited.
  bool clear_unchosen_traces = false;

  friend bool operator==(const LinearSarsaParams&, const LinearSarsaParams&) = default;
};

/// Throws std::invalid_argument naming the bad parameter (alpha not in (0, 1], gamma or lambda
/// not in [0, 1], initial_value not finite).
void validate(const LinearSarsaParams& params);

/// Eligibility traces held outside a learner: several actors that update one set of weights (a
/// team's shared learner) each keep their own and swap them in for their update.
struct LinearTraces {
  Eigen::VectorXd traces;
  std::vector<Eigen::Index> active;
  std::vector<char> is_active;
};

/// SARSA(lambda) with replacing traces over tile-coded features.
class LinearSarsaLambda {
 public:
  /// Validates both (std::invalid_argument) and sets every weight to
  /// initial_value / tiles_per_point, every trace to 0.
  LinearSarsaLambda(TileCodingSpec coding, LinearSarsaParams params);

  /// The tile coder.
  const TileCoder& coder() const { return coder_; }
  /// The parameters.
  const LinearSarsaParams& params() const { return params_; }
  /// Changes the step size (a schedule's value for the episode); validated as alpha.
  void set_alpha(double alpha);
  /// Turns the study's trace rule (LinearSarsaParams::clear_unchosen_traces) on or off.
  void set_clear_unchosen_traces(bool on) { params_.clear_unchosen_traces = on; }
  /// Actions.
  int num_actions() const { return coder_.spec().num_actions; }

  /// Q(state, action).
  double value(const double* state, int action) const;
  /// Q(state, a) for every action, into `out` (resized to num_actions()).
  void values(const double* state, std::vector<double>& out) const;

  /// Starts an episode: every trace 0.
  void begin_episode();
  /// One update for the decision (s, a) that earned `reward` over `duration` (the discount is
  /// gamma^duration; 1 for an ordinary step) and was followed by (s2, a2), or ended the episode
  /// (`terminal`: bootstrap 0, traces cut; s2 and a2 are then not read). Returns the TD error.
  /// delta = r + gamma^d Q(s2, a2) - Q(s, a); with clear_unchosen_traces e(tiles of s, b) = 0
  /// for every b != a; then e(tiles of s, a) = 1 (replacing);
  /// w += alpha / tiles * delta * e (then rounded to float if float_weights);
  /// e *= gamma^d lambda. Both vector operations run on the
  /// Eigen indexed view of the tiles whose trace is non-zero (the rest of e is 0, so the
  /// result is the dense one bit for bit, at the cost of the episode's tiles, not the table's).
  double update(const double* s, int a, double reward, const double* s2, int a2, bool terminal,
                double duration = 1.0);

  /// The weights (one per tile of the table).
  const Eigen::VectorXd& weights() const { return weights_; }
  /// The weights, writable (a loaded policy).
  Eigen::VectorXd& weights() { return weights_; }
  /// The eligibility traces.
  const Eigen::VectorXd& traces() const { return traces_; }
  /// A set of zero traces of this learner's size (for swap_traces).
  LinearTraces make_traces() const;
  /// Exchanges the learner's traces with `other` (made by make_traces()); constant time.
  void swap_traces(LinearTraces& other);
  /// Bytes of weights and traces.
  std::uint64_t memory_bytes() const {
    return static_cast<std::uint64_t>(weights_.size() + traces_.size()) * sizeof(double);
  }

 private:
  double sum(const std::vector<std::uint32_t>& tiles) const;

  TileCoder coder_;
  LinearSarsaParams params_;
  Eigen::VectorXd weights_;
  Eigen::VectorXd traces_;
  std::vector<Eigen::Index> active_;  ///< tiles whose trace may be non-zero this episode
  std::vector<char> is_active_;
  mutable std::vector<std::uint32_t> tiles_;
  mutable std::vector<std::uint32_t> next_tiles_;
};

/// argmax over `n` doubles, ties broken uniformly by `rng` (no draw when the maximum is unique).
std::uint32_t argmax_random_tie(const double* values, std::uint32_t n, Rng& rng);

/// Epsilon-greedy over `n` doubles with EpsilonGreedyPolicy's draws: one 64-bit draw decides
/// whether to explore (its top 53 bits) and the random action (its low 32 bits), then the
/// greedy action (ties drawn from `rng`) is computed either way.
std::uint32_t epsilon_greedy(const double* values, std::uint32_t n, double epsilon, Rng& rng);

}  // namespace pitch::learning
