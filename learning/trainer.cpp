#include "learning/trainer.h"
#include "learning/format_value.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "learning/policy.h"
#include "learning/updates.h"

namespace pitch::learning {

void validate(const LearnerConfig& config) {
  check_range("gamma", config.gamma, 0.0, 1.0);
  if (!(config.beta >= 0.0) || !std::isfinite(config.beta))
    throw std::invalid_argument("beta must be >= 0 and finite (got " + format_value(config.beta) +
                                ")");
  if (config.entities < 1)
    throw std::invalid_argument("entities must be >= 1 (got " + std::to_string(config.entities) +
                                ")");
  if (!std::isfinite(config.initial_q))
    throw std::invalid_argument("initial_q must be finite (got " + format_value(config.initial_q) +
                                ")");
  if (config.max_table_bytes == 0)
    throw std::invalid_argument("max_table_bytes must be positive (got 0)");
}

TableInfo make_table_info(const LearnerConfig& config, std::uint64_t world_hash) {
  TableInfo info;
  info.algorithm = config.algo;
  info.alpha = config.alpha.start();
  info.gamma = config.gamma;
  info.epsilon = config.epsilon.start();
  info.beta = config.beta;
  info.world_hash = world_hash;
  return info;
}

int entity_count(const LearnerConfig& config) {
  return config.algo == Algorithm::OptimizedSarsa ? config.entities : 1;
}

Trainer::Trainer(const LearnerConfig& config, const EnvironmentFactory& factory, std::uint64_t seed)
    : config_(config), seed_(seed) {
  validate(config_);
  if (!factory) throw std::invalid_argument("Trainer: the environment factory is empty");
  const int k = entity_count(config_);
  for (int i = 0; i < k; ++i) {
    std::unique_ptr<Environment> env = factory();
    if (!env) throw std::invalid_argument("Trainer: the environment factory returned null");
    if (i == 0) {
      states_ = env->num_states();
      actions_ = env->num_actions();
      if (states_ == 0 || actions_ == 0)
        throw std::invalid_argument("Trainer: the environment has no states or no actions");
    } else if (env->num_states() != states_ || env->num_actions() != actions_) {
      throw std::invalid_argument("Trainer: environment copies disagree on their dimensions");
    }
    envs_.push_back(std::move(env));
    rngs_.emplace_back(derive_seed(seed_, static_cast<std::uint64_t>(i)));
  }
  for (int i = 0; i < k; ++i) {
    if (config_.table == TableKind::Dense)
      q_.emplace_back(std::in_place_type<QTable>, states_, actions_, config_.initial_q,
                      config_.max_table_bytes);
    else
      q_.emplace_back(std::in_place_type<SparseQTable>, states_, actions_, config_.initial_q,
                      config_.max_table_bytes);
    const bool sparse = config_.table == TableKind::Sparse;
    if (config_.alpha.needs_visits())
      q_visits_.emplace_back(static_cast<std::uint64_t>(states_) * actions_, sparse,
                             config_.max_table_bytes);
    else
      q_visits_.emplace_back();
    if (config_.algo == Algorithm::Td0) {
      v_.emplace_back(states_, config_.initial_q, config_.max_table_bytes);
      if (config_.alpha.needs_visits())
        v_visits_.emplace_back(states_, sparse, config_.max_table_bytes);
      else
        v_visits_.emplace_back();
    } else {
      v_visits_.emplace_back();
    }
  }
}

Trainer::~Trainer() = default;

VTable& Trainer::v(int entity) {
  if (v_.empty()) throw std::logic_error("Trainer::v: only td0 learns a V table");
  return v_[entity];
}

const VTable& Trainer::v(int entity) const {
  if (v_.empty()) throw std::logic_error("Trainer::v: only td0 learns a V table");
  return v_[entity];
}

TrainerState Trainer::state() const {
  TrainerState st;
  st.episode = episode_;
  st.total_steps = total_steps_;
  for (const Rng& r : rngs_) st.rngs.push_back(r.state());
  return st;
}

void Trainer::set_state(const TrainerState& state) {
  if (state.rngs.size() != rngs_.size())
    throw std::invalid_argument("Trainer::set_state: " + std::to_string(state.rngs.size()) +
                                " Rng states for " + std::to_string(rngs_.size()) + " entities");
  episode_ = state.episode;
  total_steps_ = state.total_steps;
  for (std::size_t i = 0; i < rngs_.size(); ++i) rngs_[i].set_state(state.rngs[i]);
}

EpisodeRecord Trainer::run_episode() {
  if (config_.table == TableKind::Dense) return run_episode_with<QTable>();
  return run_episode_with<SparseQTable>();
}

void Trainer::train(std::uint64_t episodes, const EpisodeCallback& on_episode) {
  for (std::uint64_t e = 0; e < episodes; ++e) {
    const EpisodeRecord record = run_episode();
    if (on_episode) on_episode(record);
  }
}

template <class Q>
EpisodeRecord Trainer::run_episode_with() {
  const std::size_t k = envs_.size();
  const double epsilon = config_.epsilon.at(episode_);
  const double alpha_episode = config_.alpha.at(episode_);
  const bool visits = config_.alpha.needs_visits();
  const double gamma = config_.gamma;
  const std::uint64_t max_steps = config_.max_steps_per_episode;

  std::vector<Q*> tables(k);
  for (std::size_t i = 0; i < k; ++i) tables[i] = &std::get<Q>(q_[i]);
  // peers[i] = every table but i's, for optimized SARSA.
  std::vector<std::vector<Q*>> peers(k);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j)
      if (j != i) peers[i].push_back(tables[j]);
  std::vector<EpsilonGreedyPolicy<Q>> policies;
  for (std::size_t i = 0; i < k; ++i) policies.emplace_back(*tables[i], epsilon);

  struct Live {
    std::uint32_t s = 0, a = 0;
    std::uint64_t steps = 0;
    double ret = 0.0;
    bool done = false, success = false, truncated = false;
  };
  std::vector<Live> live(k);
  for (std::size_t i = 0; i < k; ++i) {
    live[i].s = envs_[i]->reset(rngs_[i]);
    live[i].a = policies[i].action(live[i].s, rngs_[i]);
  }

  std::size_t running = k;
  while (running > 0) {
    for (std::size_t i = 0; i < k; ++i) {
      Live& e = live[i];
      if (e.done) continue;
      Rng& rng = rngs_[i];
      Q& q = *tables[i];
      const Step st = envs_[i]->step(e.a, rng);
      ++e.steps;
      e.ret += st.reward;
      const double alpha =
          visits ? config_.alpha.at(episode_, q_visits_[i].increment(
                                                  static_cast<std::uint64_t>(e.s) * actions_ + e.a))
                 : alpha_episode;
      std::uint32_t a2 = 0;
      switch (config_.algo) {
        case Algorithm::QLearning:
          q_learning_update(q, e.s, e.a, st.reward, st.next_state, alpha, gamma, st.terminal);
          if (!st.terminal) a2 = policies[i].action(st.next_state, rng);
          break;
        case Algorithm::Sarsa:
          if (!st.terminal) a2 = policies[i].action(st.next_state, rng);
          sarsa_update(q, e.s, e.a, st.reward, st.next_state, a2, alpha, gamma, st.terminal);
          break;
        case Algorithm::OptimizedSarsa:
          if (!st.terminal) a2 = policies[i].action(st.next_state, rng);
          optimized_sarsa_update(q, std::span<Q* const>(peers[i]), e.s, e.a, st.reward,
                                 st.next_state, a2, alpha, config_.beta, gamma, st.terminal);
          break;
        case Algorithm::Td0: {
          if (!st.terminal) a2 = policies[i].action(st.next_state, rng);
          sarsa_update(q, e.s, e.a, st.reward, st.next_state, a2, alpha, gamma, st.terminal);
          const double alpha_v =
              visits ? config_.alpha.at(episode_, v_visits_[i].increment(e.s)) : alpha_episode;
          td0_update(v_[i], e.s, st.reward, st.next_state, alpha_v, gamma, st.terminal);
          break;
        }
      }
      e.s = st.next_state;
      e.a = a2;
      const bool cut = st.truncated || (max_steps != 0 && e.steps >= max_steps);
      if (st.terminal || cut) {
        e.done = true;
        e.success = st.success;
        e.truncated = !st.terminal;
        --running;
      }
    }
  }

  EpisodeRecord rec;
  rec.episode = episode_;
  rec.epsilon = epsilon;
  rec.steps = live[0].steps;
  rec.ret = live[0].ret;
  rec.success = live[0].success;
  rec.truncated = live[0].truncated;
  for (std::size_t i = 0; i < k; ++i) {
    rec.mean_steps += static_cast<double>(live[i].steps);
    rec.mean_return += live[i].ret;
    rec.success_rate += live[i].success ? 1.0 : 0.0;
    total_steps_ += live[i].steps;
    Metrics m;
    envs_[i]->episode_metrics(m);
    if (i == 0) {
      rec.extra = m;
      rec.extra_mean = m;
    } else {
      for (std::size_t j = 0; j < m.size() && j < rec.extra_mean.size(); ++j)
        rec.extra_mean[j].second += m[j].second;
    }
  }
  const double kd = static_cast<double>(k);
  rec.mean_steps /= kd;
  rec.mean_return /= kd;
  rec.success_rate /= kd;
  for (auto& [name, value] : rec.extra_mean) value /= kd;
  ++episode_;
  return rec;
}

template EpisodeRecord Trainer::run_episode_with<QTable>();
template EpisodeRecord Trainer::run_episode_with<SparseQTable>();

}  // namespace pitch::learning
