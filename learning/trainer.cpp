#include "learning/trainer.h"
#include "learning/format_value.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "learning/policy.h"
#include "learning/tabular_features.h"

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
  check_range("lambda", config.lambda, 0.0, 1.0);
}

TableInfo make_table_info(const LearnerConfig& config, std::uint64_t world_hash) {
  TableInfo info;
  info.algorithm = config.algo;
  info.alpha = config.alpha.start;
  info.gamma = config.gamma;
  info.epsilon = config.epsilon.start;
  info.beta = config.beta;
  info.world_hash = world_hash;
  return info;
}

int entity_count(const LearnerConfig& config) {
  return config.algo == Algorithm::OptimizedSarsa ? config.entities : 1;
}

namespace {

/// A single-agent Environment seen as a one-agent MultiAgentEnvironment (team 0).
class SingleAgentAdapter final : public MultiAgentEnvironment {
 public:
  explicit SingleAgentAdapter(Environment& env) : env_(env) {}
  std::uint32_t num_states() const override { return env_.num_states(); }
  std::uint32_t num_actions() const override { return env_.num_actions(); }
  int num_agents() const override { return 1; }
  int team(int) const override { return 0; }
  void reset(Rng& rng, std::span<std::uint32_t> states) override { states[0] = env_.reset(rng); }
  void step(std::span<const std::uint32_t> actions, Rng& rng, std::span<Step> steps) override {
    steps[0] = env_.step(actions[0], rng);
  }
  void episode_metrics(Metrics& out) const override { env_.episode_metrics(out); }
  std::vector<std::string> metric_names() const override { return env_.metric_names(); }

 private:
  Environment& env_;
};

}  // namespace

Trainer::Trainer(const LearnerConfig& config, const EnvironmentFactory& factory, std::uint64_t seed)
    : config_(config), seed_(seed) {
  validate(config_);
  if (!factory) throw std::invalid_argument("Trainer: the environment factory is empty");
  if (config_.algo == Algorithm::SarsaLambda) {
    build_unit_tile_actor(factory);
    return;
  }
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
    adapters_.push_back(std::make_unique<SingleAgentAdapter>(*envs_.back()));
    rngs_.emplace_back(derive_seed(seed_, kFirstActorStream + static_cast<std::uint64_t>(i)));
  }
  for (int i = 0; i < k; ++i) copies_.push_back({adapters_[i].get(), i, 1, &rngs_[i]});
  build_actors(std::vector<int>(static_cast<std::size_t>(k), 0));
}

Trainer::Trainer(const LearnerConfig& config, const MultiAgentFactory& factory, std::uint64_t seed)
    : config_(config), seed_(seed) {
  validate(config_);
  if (!factory) throw std::invalid_argument("Trainer: the environment factory is empty");
  multi_ = factory();
  if (!multi_) throw std::invalid_argument("Trainer: the environment factory returned null");
  states_ = multi_->num_states();
  actions_ = multi_->num_actions();
  const int n = multi_->num_agents();
  if (states_ == 0 || actions_ == 0 || n < 1)
    throw std::invalid_argument("Trainer: the environment has no states, actions or agents");
  std::vector<int> teams;
  for (int a = 0; a < n; ++a) {
    teams.push_back(multi_->team(a));
    rngs_.emplace_back(derive_seed(seed_, kFirstActorStream + static_cast<std::uint64_t>(a)));
  }
  env_rngs_.emplace_back(derive_seed(seed_, kEnvironmentStream));
  copies_.push_back({multi_.get(), 0, n, &env_rngs_[0]});
  build_actors(teams);
}

Trainer::Trainer(const LearnerConfig& config, const FeatureEnvironmentFactory& factory,
                 const TileCodingSpec& coding, std::uint64_t seed)
    : config_(config), seed_(seed) {
  validate(config_);
  if (config_.algo != Algorithm::SarsaLambda)
    throw std::invalid_argument("Trainer: a feature environment needs sarsa-lambda (got " +
                                std::string(to_string(config_.algo)) + ")");
  if (config_.alpha.needs_visits())
    throw std::invalid_argument("Trainer: " +
                                visits_refusal(Algorithm::SarsaLambda, ScheduleDecay::Visits));
  if (!factory) throw std::invalid_argument("Trainer: the environment factory is empty");
  feature_env_ = factory();
  if (!feature_env_) throw std::invalid_argument("Trainer: the environment factory returned null");
  actions_ = feature_env_->num_actions();
  if (coding.num_variables != feature_env_->num_variables() ||
      coding.num_actions != static_cast<int>(actions_))
    throw std::invalid_argument("Trainer: the tile coding does not fit the environment");
  build_linear_learner(coding, false);
}

void Trainer::build_linear_learner(const TileCodingSpec& coding, bool float_weights) {
  LinearSarsaParams params;
  params.float_weights = float_weights;
  params.alpha = config_.alpha.at(0);
  params.gamma = config_.gamma;
  params.lambda = config_.lambda;
  params.initial_value = config_.initial_q;
  linear_ = std::make_unique<LinearSarsaLambda>(coding, params);
  algos_.push_back(Algorithm::SarsaLambda);
  rngs_.emplace_back(derive_seed(seed_, kFirstActorStream));
}

void Trainer::build_unit_tile_actor(const EnvironmentFactory& factory) {
  if (config_.alpha.needs_visits())
    throw std::invalid_argument("Trainer: " +
                                visits_refusal(Algorithm::SarsaLambda, ScheduleDecay::Visits));
  std::unique_ptr<Environment> env = factory();
  if (!env) throw std::invalid_argument("Trainer: the environment factory returned null");
  states_ = env->num_states();
  actions_ = env->num_actions();
  if (states_ == 0 || actions_ == 0)
    throw std::invalid_argument("Trainer: the environment has no states or no actions");
  // Weights and traces (doubles) and the float Q table they are copied into: checked together
  // against the one table limit before anything is allocated.
  const std::uint64_t bytes = unit_tile_bytes(states_, actions_);
  if (bytes > config_.max_table_bytes)
    throw TableTooLarge("sarsa-lambda unit-tile weights, traces and Q", states_, actions_, bytes,
                        config_.max_table_bytes);
  const TileCodingSpec coding = unit_tile_coding(states_, actions_);
  envs_.push_back(std::move(env));
  feature_env_ = std::make_unique<TabularFeatures>(*envs_.back());
  build_linear_learner(coding, true);
  q_.emplace_back(std::in_place_type<QTable>, states_, actions_, config_.initial_q,
                  config_.max_table_bytes);
  q_visits_.emplace_back();
  state_visits_.emplace_back(states_, false, config_.max_table_bytes);
  table_of_.push_back(0);
  v_visits_.emplace_back();
}

// The weights are float values (float_weights): the copy is exact. Only the tiles of this
// episode's decisions can have changed (the traces are non-zero on them alone), so only their
// states' rows are copied (on 1602 areas a whole copy would cost 12.8 M values an episode).
void Trainer::copy_weights_to_table() {
  QTable& q = std::get<QTable>(q_[0]);
  const Eigen::VectorXd& w = linear_->weights();
  std::sort(touched_.begin(), touched_.end());
  touched_.erase(std::unique(touched_.begin(), touched_.end()), touched_.end());
  for (std::uint32_t s : touched_)
    for (std::uint32_t a = 0; a < actions_; ++a)
      q.at(s, a) = static_cast<float>(w[static_cast<Eigen::Index>(unit_tile_index(states_, s, a))]);
  touched_.clear();
}

LinearSarsaLambda& Trainer::linear_learner() {
  if (!linear_) throw std::logic_error("Trainer::linear_learner: not a linear trainer");
  return *linear_;
}

const LinearSarsaLambda& Trainer::linear_learner() const {
  if (!linear_) throw std::logic_error("Trainer::linear_learner: not a linear trainer");
  return *linear_;
}

FeatureEnvironment& Trainer::feature_environment() {
  if (!feature_env_) throw std::logic_error("Trainer::feature_environment: not a linear trainer");
  return *feature_env_;
}

EpisodeRecord Trainer::run_linear_episode() {
  LinearSarsaLambda& learner = *linear_;
  FeatureEnvironment& env = *feature_env_;
  const bool tabular = unit_tiles();  // a tabular world through unit tiles
  Rng& rng = rngs_[0];
  const double epsilon = config_.epsilon.at(episode_);
  learner.set_alpha(config_.alpha.at(episode_));
  const std::uint64_t max_steps = config_.max_steps_per_episode;
  const auto n = static_cast<std::size_t>(env.num_variables());
  std::vector<double> s(n), s2(n), q;
  EpisodeRecord rec;
  rec.episode = episode_;
  rec.epsilon = epsilon;
  learner.begin_episode();
  env.reset(rng, s);
  learner.values(s.data(), q);
  std::uint32_t a = epsilon_greedy(q.data(), actions_, epsilon, rng);
  for (;;) {
    if (tabular) {
      touched_.push_back(static_cast<std::uint32_t>(s[0]));
      state_visits_[0].increment(static_cast<std::uint32_t>(s[0]));
    }
    const FeatureStep st = env.step(a, rng, s2);
    ++rec.steps;
    rec.ret += st.reward;
    const bool cut = st.truncated || (max_steps != 0 && rec.steps >= max_steps);
    if (st.terminal) {
      learner.update(s.data(), static_cast<int>(a), st.reward, nullptr, 0, true, st.duration);
    } else if (!cut || tabular) {
      // A tabular world's cut decision is learned from as the tabular actors do: the next
      // action is drawn and bootstrapped from (so the Rng advances as theirs).
      learner.values(s2.data(), q);
      const std::uint32_t a2 = epsilon_greedy(q.data(), actions_, epsilon, rng);
      learner.update(s.data(), static_cast<int>(a), st.reward, s2.data(), static_cast<int>(a2),
                     false, st.duration);
      if (!cut) {
        s.swap(s2);
        a = a2;
        continue;
      }
    }
    rec.success = st.success;
    rec.truncated = !st.terminal;
    break;
  }
  learner.begin_episode();  // traces cut at every end, truncations included
  rec.env_steps = rec.steps;
  rec.mean_steps = static_cast<double>(rec.steps);
  rec.mean_return = rec.ret;
  rec.success_rate = rec.success ? 1.0 : 0.0;
  env.episode_metrics(rec.extra);
  rec.extra_mean = rec.extra;
  total_steps_ += rec.steps;
  ++episode_;
  if (tabular) copy_weights_to_table();
  return rec;
}

bool shares_one_table(const LearnerConfig& config, Algorithm algo, int team_size) {
  return algo == Algorithm::OptimizedSarsa && config.beta == 1.0 && team_size > 1;
}

void Trainer::build_actors(const std::vector<int>& teams) {
  const std::size_t k = teams.size();
  const bool sparse = config_.table == TableKind::Sparse;
  const auto add_table = [&] {
    if (!sparse)
      q_.emplace_back(std::in_place_type<QTable>, states_, actions_, config_.initial_q,
                      config_.max_table_bytes);
    else
      q_.emplace_back(std::in_place_type<SparseQTable>, states_, actions_, config_.initial_q,
                      config_.max_table_bytes);
    if (config_.alpha.needs_visits())
      q_visits_.emplace_back(static_cast<std::uint64_t>(states_) * actions_, sparse,
                             config_.max_table_bytes);
    else
      q_visits_.emplace_back();
    state_visits_.emplace_back(states_, sparse, config_.max_table_bytes);
  };
  std::map<int, int> shared_table_of_team;  // team -> its one table
  for (std::size_t i = 0; i < k; ++i) {
    const int team = teams[i];
    const Algorithm algo = team == 0 ? config_.algo : config_.opponent_algo.value_or(config_.algo);
    algos_.push_back(algo);
    const int team_size = static_cast<int>(std::count(teams.begin(), teams.end(), team));
    if (shares_one_table(config_, algo, team_size)) {
      const auto [it, first] = shared_table_of_team.try_emplace(team, static_cast<int>(q_.size()));
      if (first) add_table();
      table_of_.push_back(it->second);
    } else {
      table_of_.push_back(static_cast<int>(q_.size()));
      add_table();
    }
    if (algo == Algorithm::Td0 && config_.alpha.needs_visits())
      v_visits_.emplace_back(states_, sparse, config_.max_table_bytes);
    else
      v_visits_.emplace_back();
  }
  // V tables: one per actor as soon as any actor learns TD(0) (v(i) is then defined for all).
  if (std::find(algos_.begin(), algos_.end(), Algorithm::Td0) != algos_.end())
    for (std::size_t i = 0; i < k; ++i)
      v_.emplace_back(states_, config_.initial_q, config_.max_table_bytes);
  if (sparse)
    build_learners<SparseQTable>(teams);
  else
    build_learners<QTable>(teams);
}

template <class Q>
void Trainer::build_learners(const std::vector<int>& teams) {
  const std::size_t k = teams.size();
  const LearnerParams params{&config_.alpha, config_.gamma, config_.beta};
  std::vector<std::unique_ptr<Learner<Q>>> out;
  for (std::size_t i = 0; i < k; ++i) {
    const auto own = static_cast<std::size_t>(table_of_[i]);
    // Peers: the other tables of the team (none when the team shares one table).
    std::vector<Peer<Q>> peers;
    for (std::size_t j = 0; j < k; ++j) {
      const auto t = static_cast<std::size_t>(table_of_[j]);
      if (j != i && teams[j] == teams[i] && t != own)
        peers.push_back({&std::get<Q>(q_[t]), &q_visits_[t]});
    }
    const bool td0 = algos_[i] == Algorithm::Td0;
    out.push_back(make_learner<Q>(algos_[i], params, std::get<Q>(q_[own]), q_visits_[own],
                                  std::move(peers), td0 ? &v_[i] : nullptr,
                                  td0 ? &v_visits_[i] : nullptr));
  }
  if constexpr (std::is_same_v<Q, QTable>)
    dense_learners_ = std::move(out);
  else
    sparse_learners_ = std::move(out);
}

Trainer::~Trainer() = default;

Environment& Trainer::environment(int entity) {
  if (multi_) throw std::logic_error("Trainer::environment: a multi-agent trainer");
  if (envs_.empty()) throw std::logic_error("Trainer::environment: a feature environment");
  return *envs_[static_cast<std::size_t>(entity)];
}

MultiAgentEnvironment& Trainer::multi_environment() {
  if (!multi_) throw std::logic_error("Trainer::multi_environment: a single-agent trainer");
  return *multi_;
}

int Trainer::table_actors(int t) const {
  return static_cast<int>(std::count(table_of_.begin(), table_of_.end(), t));
}

int Trainer::table_owner(int t) const {
  for (std::size_t i = 0; i < table_of_.size(); ++i)
    if (table_of_[i] == t) return static_cast<int>(i);
  throw std::out_of_range("Trainer::table_owner: no table " + std::to_string(t));
}

Algorithm Trainer::algorithm(int entity) const {
  return algos_[static_cast<std::size_t>(entity)];
}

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
  for (const Rng& r : env_rngs_) st.rngs.push_back(r.state());
  return st;
}

void Trainer::set_state(const TrainerState& state) {
  if (state.rngs.size() != num_streams())
    throw std::invalid_argument("Trainer::set_state: " + std::to_string(state.rngs.size()) +
                                " Rng states for " + std::to_string(num_streams()) + " streams");
  episode_ = state.episode;
  total_steps_ = state.total_steps;
  for (std::size_t i = 0; i < rngs_.size(); ++i) rngs_[i].set_state(state.rngs[i]);
  for (std::size_t i = 0; i < env_rngs_.size(); ++i)
    env_rngs_[i].set_state(state.rngs[rngs_.size() + i]);
}

EpisodeRecord Trainer::run_episode() {
  if (linear_) return run_linear_episode();
  if (!team_linear_.empty()) return run_team_linear_episode();
  if (config_.table == TableKind::Dense) return run_episode_with<QTable>();
  return run_episode_with<SparseQTable>();
}

void Trainer::train(std::uint64_t episodes, const EpisodeCallback& on_episode) {
  for (std::uint64_t e = 0; e < episodes; ++e) {
    const EpisodeRecord record = run_episode();
    if (on_episode) on_episode(record);
  }
}

bool Trainer::charged_copy(std::size_t copy) const {
  // Copy 0 is actor 0's own. Another copy's transitions reach actor 0's table only when its
  // actor shares them: OptimizedSarsa with beta > 0 (weighted by beta; beta = 1: one table).
  // At beta = 0 actor 0 learns from its own copy alone and is SARSA bit for bit, so it is
  // charged as SARSA is, not for its peers' copies.
  return copy == 0 || (config_.algo == Algorithm::OptimizedSarsa && config_.beta > 0.0);
}

/// One episode of the tabular actors in named phases: start (reset every copy, draw the first
/// actions), then per environment step of a copy act, observe (returns, visits, off-policy
/// updates), choose (the next actions) and learn (on-policy updates, advance), then record.
template <class Q>
struct Trainer::EpisodeRun {
  /// One actor's episode so far.
  struct Live {
    std::uint32_t s = 0, a = 0, a2 = 0;
    std::uint64_t steps = 0;
    double ret = 0.0;
    bool success = false, truncated = false;
  };

  Trainer& t;
  std::vector<std::unique_ptr<Learner<Q>>>& learners;
  std::vector<EpsilonGreedyPolicy<Q>> policies;
  std::vector<Live> live;
  std::vector<std::uint32_t> actions;
  std::vector<Step> steps;
  std::uint64_t env_steps = 0;

  EpisodeRun(Trainer& trainer, double epsilon)
      : t(trainer),
        learners(learners_of(trainer)),
        live(trainer.table_of_.size()),
        actions(trainer.table_of_.size()),
        steps(trainer.table_of_.size()) {
    for (std::size_t i = 0; i < t.table_of_.size(); ++i)
      policies.emplace_back(std::get<Q>(t.q(static_cast<int>(i))), epsilon);
  }

  static std::vector<std::unique_ptr<Learner<Q>>>& learners_of(Trainer& trainer) {
    if constexpr (std::is_same_v<Q, QTable>)
      return trainer.dense_learners_;
    else
      return trainer.sparse_learners_;
  }

  /// Every copy reset; every actor's first state and action.
  void start() {
    std::vector<std::uint32_t> states(live.size());
    for (const Copy& c : t.copies_) {
      c.env->reset(*c.rng, std::span<std::uint32_t>(states.data() + c.first, c.agents));
      for (int j = 0; j < c.agents; ++j) {
        const auto i = static_cast<std::size_t>(c.first + j);
        live[i].s = states[i];
        live[i].a = policies[i].action(live[i].s, t.rngs_[i]);
      }
    }
  }

  /// One environment step of copy `ci` with its actors' chosen actions; charged to actor 0
  /// when its experience reaches actor 0's table (Trainer::charged_copy).
  void act(std::size_t ci, std::size_t first, std::size_t n) {
    const Copy& c = t.copies_[ci];
    for (std::size_t i = first; i < first + n; ++i) actions[i] = live[i].a;
    c.env->step(std::span<const std::uint32_t>(actions.data() + first, n), *c.rng,
                std::span<Step>(steps.data() + first, n));
    if (t.charged_copy(ci)) ++env_steps;
  }

  /// The step's rewards and state visits; off-policy actors learn before the next actions.
  void observe(std::size_t first, std::size_t n) {
    for (std::size_t i = first; i < first + n; ++i) {
      const Step& st = steps[i];
      ++live[i].steps;
      live[i].ret += st.reward;
      t.state_visits_[static_cast<std::size_t>(t.table_of_[i])].increment(live[i].s);
      if (learners[i]->off_policy())
        learners[i]->update({live[i].s, live[i].a, st.reward, st.next_state, 0, st.terminal},
                            t.episode_);
    }
  }

  /// Every actor's next action (none after a terminal step).
  void choose(std::size_t first, std::size_t n) {
    for (std::size_t i = first; i < first + n; ++i)
      live[i].a2 = steps[i].terminal ? 0 : policies[i].action(steps[i].next_state, t.rngs_[i]);
  }

  /// On-policy actors learn with the next action; every actor moves on. True when the copy's
  /// episode ended (a terminal, truncated or cut step of any of its actors).
  bool learn(std::size_t first, std::size_t n) {
    const std::uint64_t max_steps = t.config_.max_steps_per_episode;
    bool ended = false;
    for (std::size_t i = first; i < first + n; ++i) {
      const Step& st = steps[i];
      Live& e = live[i];
      if (!learners[i]->off_policy())
        learners[i]->update({e.s, e.a, st.reward, st.next_state, e.a2, st.terminal}, t.episode_);
      e.s = st.next_state;
      e.a = e.a2;
      const bool cut = st.truncated || (max_steps != 0 && e.steps >= max_steps);
      if (st.terminal || cut) {
        e.success = st.success;
        e.truncated = !st.terminal;
        ended = true;
      }
    }
    return ended;
  }

  /// One step of copy `ci`; true when its episode ended.
  bool step(std::size_t ci) {
    const Copy& c = t.copies_[ci];
    const auto first = static_cast<std::size_t>(c.first);
    const auto n = static_cast<std::size_t>(c.agents);
    act(ci, first, n);
    observe(first, n);
    choose(first, n);
    return learn(first, n);
  }

  /// The episode's record: actor 0's figures, the means over actors, the copies' metrics
  /// (copy 0's and their mean); adds the actors' steps to the trainer's total.
  EpisodeRecord record(double epsilon) {
    EpisodeRecord rec;
    rec.episode = t.episode_;
    rec.epsilon = epsilon;
    rec.steps = live[0].steps;
    rec.ret = live[0].ret;
    rec.success = live[0].success;
    rec.truncated = live[0].truncated;
    rec.env_steps = env_steps;
    for (const Live& e : live) {
      rec.mean_steps += static_cast<double>(e.steps);
      rec.mean_return += e.ret;
      rec.success_rate += e.success ? 1.0 : 0.0;
      t.total_steps_ += e.steps;
    }
    for (std::size_t ci = 0; ci < t.copies_.size(); ++ci) {
      Metrics m;
      t.copies_[ci].env->episode_metrics(m);
      if (ci == 0) {
        rec.extra = m;
        rec.extra_mean = m;
      } else {
        for (std::size_t j = 0; j < m.size() && j < rec.extra_mean.size(); ++j)
          rec.extra_mean[j].second += m[j].second;
      }
    }
    const double kd = static_cast<double>(live.size());
    rec.mean_steps /= kd;
    rec.mean_return /= kd;
    rec.success_rate /= kd;
    for (auto& [name, value] : rec.extra_mean) value /= static_cast<double>(t.copies_.size());
    return rec;
  }
};

template <class Q>
EpisodeRecord Trainer::run_episode_with() {
  const double epsilon = config_.epsilon.at(episode_);
  EpisodeRun<Q> run(*this, epsilon);
  run.start();
  // Every copy steps in turn until its episode ends.
  std::vector<bool> copy_done(copies_.size(), false);
  std::size_t running = copies_.size();
  while (running > 0)
    for (std::size_t ci = 0; ci < copies_.size(); ++ci)
      if (!copy_done[ci] && run.step(ci)) {
        copy_done[ci] = true;
        --running;
      }
  EpisodeRecord rec = run.record(epsilon);
  ++episode_;
  return rec;
}
template EpisodeRecord Trainer::run_episode_with<QTable>();
template EpisodeRecord Trainer::run_episode_with<SparseQTable>();

}  // namespace pitch::learning
