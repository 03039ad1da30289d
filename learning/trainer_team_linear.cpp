// pitch::learning: the Trainer's linear team actors. A multi-agent environment that offers real
// state variables (MultiAgentEnvironment::features) is trained by LinearSarsaLambda learners,
// one per actor or one per team (shared weights, each actor its own traces). Every actor acts
// epsilon-greedily on its learner's values with its own Rng; after each environment step every
// actor draws its next action, then learns from its decision (a time limit bootstraps from the
// next state, as the tabular team actors do; a terminal step bootstraps 0). Traces are cut at
// every episode end.
#include <stdexcept>
#include <string>

#include "learning/trainer.h"

namespace pitch::learning {

Trainer::Trainer(const LearnerConfig& config, const MultiAgentFactory& factory,
                 const TileCodingSpec& coding, bool shared, std::uint64_t seed)
    : config_(config), seed_(seed) {
  validate(config_);
  if (config_.algo != Algorithm::SarsaLambda ||
      (config_.opponent_algo && *config_.opponent_algo != Algorithm::SarsaLambda))
    throw std::invalid_argument("Trainer: linear team actors need sarsa-lambda on both teams");
  if (config_.alpha.needs_visits())
    throw std::invalid_argument("Trainer: " +
                                visits_refusal(Algorithm::SarsaLambda, ScheduleDecay::Visits));
  if (!factory) throw std::invalid_argument("Trainer: the environment factory is empty");
  multi_ = factory();
  if (!multi_) throw std::invalid_argument("Trainer: the environment factory returned null");
  states_ = multi_->num_states();
  actions_ = multi_->num_actions();
  const int n = multi_->num_agents();
  if (actions_ == 0 || n < 1 || multi_->num_variables() < 1)
    throw std::invalid_argument("Trainer: the environment has no actions, agents or variables");
  if (coding.num_variables != multi_->num_variables() ||
      coding.num_actions != static_cast<int>(actions_))
    throw std::invalid_argument("Trainer: the tile coding does not fit the environment");
  LinearSarsaParams params;
  params.alpha = config_.alpha.at(0);
  params.gamma = config_.gamma;
  params.lambda = config_.lambda;
  params.initial_value = config_.initial_q;
  std::vector<int> learner_of_team;
  for (int a = 0; a < n; ++a) {
    rngs_.emplace_back(derive_seed(seed_, kFirstActorStream + static_cast<std::uint64_t>(a)));
    algos_.push_back(Algorithm::SarsaLambda);
    const auto team = static_cast<std::size_t>(multi_->team(a));
    if (shared && team < learner_of_team.size() && learner_of_team[team] >= 0) {
      linear_of_.push_back(learner_of_team[team]);
    } else {
      team_linear_.push_back(std::make_unique<LinearSarsaLambda>(coding, params));
      linear_of_.push_back(static_cast<int>(team_linear_.size()) - 1);
      if (learner_of_team.size() <= team) learner_of_team.resize(team + 1, -1);
      learner_of_team[team] = linear_of_.back();
    }
  }
  if (shared)
    for (int a = 0; a < n; ++a)
      team_traces_.push_back(team_linear_[static_cast<std::size_t>(linear_of_[a])]->make_traces());
  env_rngs_.emplace_back(derive_seed(seed_, kEnvironmentStream));
}

// One actor's update; a shared learner works on the actor's own traces, swapped in for it.
double Trainer::team_linear_update(std::size_t agent, const double* s, std::uint32_t a,
                                   const Step& st, const double* s2, std::uint32_t a2) {
  LinearSarsaLambda& l = *team_linear_[static_cast<std::size_t>(linear_of_[agent])];
  const bool own_traces = !team_traces_.empty();
  if (own_traces) l.swap_traces(team_traces_[agent]);
  const double delta = l.update(s, static_cast<int>(a), st.reward, st.terminal ? nullptr : s2,
                                static_cast<int>(a2), st.terminal);
  if (own_traces) l.swap_traces(team_traces_[agent]);
  return delta;
}

EpisodeRecord Trainer::run_team_linear_episode() {
  MultiAgentEnvironment& env = *multi_;
  const auto n = static_cast<std::size_t>(env.num_agents());
  const auto v = static_cast<std::size_t>(env.num_variables());
  const double epsilon = config_.epsilon.at(episode_);
  const std::uint64_t max_steps = config_.max_steps_per_episode;
  for (auto& l : team_linear_) {
    l->set_alpha(config_.alpha.at(episode_));
    l->begin_episode();
  }
  std::vector<double> s(n * v), s2(n * v), q;
  std::vector<std::uint32_t> states(n), a(n), a2(n);
  std::vector<Step> steps(n);
  std::vector<double> returns(n, 0.0);
  const auto choose = [&](std::size_t k, const double* x) {
    team_linear_[static_cast<std::size_t>(linear_of_[k])]->values(x, q);
    return epsilon_greedy(q.data(), actions_, epsilon, rngs_[k]);
  };
  env.reset(env_rngs_[0], states);
  for (std::size_t k = 0; k < n; ++k) {
    env.features(static_cast<int>(k), std::span<double>(s.data() + k * v, v));
    a[k] = choose(k, s.data() + k * v);
  }
  EpisodeRecord rec;
  rec.episode = episode_;
  rec.epsilon = epsilon;
  for (;;) {
    env.step(a, env_rngs_[0], steps);
    ++rec.steps;
    bool ended = max_steps != 0 && rec.steps >= max_steps;
    for (std::size_t k = 0; k < n; ++k) {
      returns[k] += steps[k].reward;
      ended = ended || steps[k].terminal || steps[k].truncated;
      env.features(static_cast<int>(k), std::span<double>(s2.data() + k * v, v));
      a2[k] = steps[k].terminal ? 0 : choose(k, s2.data() + k * v);
    }
    for (std::size_t k = 0; k < n; ++k)
      team_linear_update(k, s.data() + k * v, a[k], steps[k], s2.data() + k * v, a2[k]);
    if (ended) break;
    s.swap(s2);
    a.swap(a2);
  }
  // Traces cut at every end, truncations included.
  for (auto& l : team_linear_) l->begin_episode();
  for (std::size_t k = 0; k < team_traces_.size(); ++k) {
    LinearSarsaLambda& l = *team_linear_[static_cast<std::size_t>(linear_of_[k])];
    l.swap_traces(team_traces_[k]);
    l.begin_episode();
    l.swap_traces(team_traces_[k]);
  }
  rec.ret = returns[0];
  rec.success = steps[0].success;
  rec.truncated = !steps[0].terminal;
  rec.env_steps = rec.steps;
  rec.mean_steps = static_cast<double>(rec.steps);
  for (std::size_t k = 0; k < n; ++k) {
    rec.mean_return += returns[k] / static_cast<double>(n);
    rec.success_rate += steps[k].success ? 1.0 / static_cast<double>(n) : 0.0;
  }
  total_steps_ += rec.steps * n;
  env.episode_metrics(rec.extra);
  rec.extra_mean = rec.extra;
  ++episode_;
  return rec;
}

}  // namespace pitch::learning
