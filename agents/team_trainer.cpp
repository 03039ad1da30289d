#include "agents/team_trainer.h"

#include "learning/policy.h"
#include "learning/updates.h"

namespace pitch::agents {
namespace {

/// Stream of the environment's placement draws (learners use streams 0 .. robots-1).
constexpr std::uint64_t kEnvStream = 1000;

}  // namespace

TeamTrainer::TeamTrainer(ConfrontationEnv& env, TeamLearnerConfig config, std::uint64_t seed)
    : env_(env), config_(config), env_rng_(learning::derive_seed(seed, kEnvStream)) {
  for (int r : env.learners()) {
    q_.emplace_back(env.num_states(), env.num_actions(), config.initial_q);
    rngs_.emplace_back(learning::derive_seed(seed, static_cast<std::uint64_t>(r)));
  }
}

TeamEpisodeRecord TeamTrainer::record() const {
  TeamEpisodeRecord out;
  out.episode = episode_;
  out.possession_ratio_home = env_.possession_ratio(0);
  out.possession_ratio_away = env_.possession_ratio(1);
  out.steal_ratio_home = env_.steal_ratio(0);
  out.steal_ratio_away = env_.steal_ratio(1);
  const auto& e = env_.episode();
  out.goals_home = e.goals[0];
  out.goals_away = e.goals[1];
  out.role_switches_home = e.role_switches[0];
  out.return_home = e.reward[0];
  out.physics_steps = e.physics_steps;
  return out;
}

void TeamTrainer::begin_episode() {
  const std::size_t n = q_.size();
  epsilon_ = config_.epsilon.at(episode_);
  env_.reset(env_rng_);
  s_.assign(n, 0);
  a_.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    s_[k] = env_.state(env_.learners()[k]);
    a_[k] = act(k, s_[k]);
  }
  in_episode_ = true;
}

std::uint32_t TeamTrainer::act(std::size_t k, std::uint32_t s) {
  return learning::EpsilonGreedyPolicy<learning::QTable>(q_[k], epsilon_).action(s, rngs_[k]);
}

bool TeamTrainer::step_epoch() {
  if (!in_episode_) begin_episode();
  const std::size_t n = q_.size();
  const bool done = env_.step(a_, rewards_);
  s2_.resize(n);
  a2_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    s2_[k] = env_.state(env_.learners()[k]);
    a2_[k] = act(k, s2_[k]);
  }
  // Epochs never end in a terminal state: the time limit bootstraps from the next state.
  const int home = static_cast<int>(env_.match().def().teams[0].robots.size());
  for (std::size_t k = 0; k < n; ++k) {
    const int team_k = env_.learners()[k] < home ? 0 : 1;
    peers_.clear();
    if (config_.share[static_cast<std::size_t>(team_k)])
      for (std::size_t j = 0; j < n; ++j)
        if (j != k && (env_.learners()[j] < home ? 0 : 1) == team_k) peers_.push_back(&q_[j]);
    learning::optimized_sarsa_update<learning::QTable>(
        q_[k], std::span<learning::QTable* const>(peers_.data(), peers_.size()), s_[k], a_[k],
        rewards_[k], s2_[k], a2_[k], config_.alpha, config_.beta, config_.gamma, false);
  }
  std::swap(s_, s2_);
  std::swap(a_, a2_);
  if (done) {
    in_episode_ = false;
    ++episode_;
  }
  return done;
}

TeamEpisodeRecord TeamTrainer::run_episode() {
  begin_episode();
  while (!step_epoch()) {
  }
  TeamEpisodeRecord r = record();
  r.episode = episode_ - 1;
  return r;
}

TeamEpisodeRecord TeamTrainer::evaluate_episode(learning::Rng& rng) {
  const std::size_t n = q_.size();
  env_.reset(rng);
  std::vector<std::uint32_t> a(n);
  std::vector<double> rewards;
  bool done = false;
  while (!done) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t s = env_.state(env_.learners()[k]);
      a[k] = learning::argmax_random_tie(q_[k].row(s), env_.num_actions(), rng);
    }
    done = env_.step(a, rewards);
  }
  return record();
}

}  // namespace pitch::agents
