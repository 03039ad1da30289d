// pitch::learning linear SARSA(lambda) over tile coding, Eigen vectors for weights and traces.
#include "learning/linear_sarsa.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "learning/policy.h"
#include "learning/schedule.h"

namespace pitch::learning {

void validate(const LinearSarsaParams& p) {
  check_alpha("alpha", p.alpha);
  if (!(p.gamma >= 0.0 && p.gamma <= 1.0))
    throw std::invalid_argument("gamma " + std::to_string(p.gamma) + " not in [0, 1]");
  if (!(p.lambda >= 0.0 && p.lambda <= 1.0))
    throw std::invalid_argument("lambda " + std::to_string(p.lambda) + " not in [0, 1]");
  if (!std::isfinite(p.initial_value))
    throw std::invalid_argument("initial value " + std::to_string(p.initial_value) + " not finite");
}

LinearSarsaLambda::LinearSarsaLambda(TileCodingSpec coding, LinearSarsaParams params)
    : coder_(std::move(coding)), params_(params) {
  validate(params_);
  const auto n = static_cast<Eigen::Index>(coder_.table_size());
  double initial = params_.initial_value / coder_.tiles_per_point();
  if (params_.float_weights) initial = static_cast<float>(initial);
  weights_ = Eigen::VectorXd::Constant(n, initial);
  traces_ = Eigen::VectorXd::Zero(n);
  is_active_.assign(static_cast<std::size_t>(n), 0);
}

void LinearSarsaLambda::begin_episode() {
  traces_(active_).setZero();
  for (Eigen::Index i : active_) is_active_[static_cast<std::size_t>(i)] = 0;
  active_.clear();
}

LinearTraces LinearSarsaLambda::make_traces() const {
  LinearTraces t;
  t.traces = Eigen::VectorXd::Zero(weights_.size());
  t.is_active.assign(static_cast<std::size_t>(weights_.size()), 0);
  return t;
}

void LinearSarsaLambda::swap_traces(LinearTraces& other) {
  if (other.traces.size() != traces_.size() || other.is_active.size() != is_active_.size())
    throw std::invalid_argument("LinearSarsaLambda::swap_traces: traces of another size");
  traces_.swap(other.traces);
  active_.swap(other.active);
  is_active_.swap(other.is_active);
}

void LinearSarsaLambda::set_alpha(double alpha) {
  LinearSarsaParams p = params_;
  p.alpha = alpha;
  validate(p);
  params_ = p;
}

double LinearSarsaLambda::sum(const std::vector<std::uint32_t>& tiles) const {
  double q = 0.0;
  for (std::uint32_t i : tiles) q += weights_[i];
  return q;
}

double LinearSarsaLambda::value(const double* state, int action) const {
  coder_.tiles(state, action, tiles_);
  return sum(tiles_);
}

void LinearSarsaLambda::values(const double* state, std::vector<double>& out) const {
  out.resize(static_cast<std::size_t>(num_actions()));
  for (int a = 0; a < num_actions(); ++a) out[static_cast<std::size_t>(a)] = value(state, a);
}

double LinearSarsaLambda::update(const double* s, int a, double reward, const double* s2, int a2,
                                 bool terminal, double duration) {
  const double discount = duration == 1.0 ? params_.gamma : std::pow(params_.gamma, duration);
  double next = 0.0;
  if (!terminal) {
    coder_.tiles(s2, a2, next_tiles_);
    next = sum(next_tiles_);
  }
  coder_.tiles(s, a, tiles_);
  const double delta = reward + discount * next - sum(tiles_);
  if (params_.clear_unchosen_traces)
    for (int b = 0; b < num_actions(); ++b) {
      if (b == a) continue;
      coder_.tiles(s, b, next_tiles_);  // (s2's tiles are not needed any more)
      for (std::uint32_t i : next_tiles_) traces_[i] = 0.0;
    }
  for (std::uint32_t i : tiles_) {
    traces_[i] = 1.0;  // replacing traces
    if (!is_active_[i]) {
      is_active_[i] = 1;
      active_.push_back(static_cast<Eigen::Index>(i));
    }
  }
  const double step = params_.alpha / coder_.tiles_per_point();
  weights_(active_) += (step * delta) * traces_(active_);
  if (params_.float_weights)
    for (Eigen::Index i : active_) weights_[i] = static_cast<float>(weights_[i]);
  const double decay = discount * params_.lambda;
  if (terminal || decay == 0.0)
    begin_episode();  // every trace 0 (lambda 0: they would be 0 after this step anyway)
  else
    traces_(active_) *= decay;
  return delta;
}

std::uint32_t argmax_random_tie(const double* values, std::uint32_t n, Rng& rng) {
  return argmax_random_tie_scan(values, n, rng);
}

std::uint32_t epsilon_greedy(const double* values, std::uint32_t n, double epsilon, Rng& rng) {
  const std::uint64_t x = rng.next();
  const bool explore = static_cast<double>(x >> 11) * 0x1.0p-53 < epsilon;
  const auto random = static_cast<std::uint32_t>(((x & 0xFFFFFFFFULL) * n) >> 32);
  const std::uint32_t greedy = argmax_random_tie(values, n, rng);
  return explore ? random : greedy;
}

}  // namespace pitch::learning
