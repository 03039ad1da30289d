#include "learning/learner.h"

#include <stdexcept>

#include "learning/updates.h"

namespace pitch::learning {
namespace {

/// The step size of (s, a): the schedule's value for this episode, or 1/n of its visits.
template <class Q>
class Base : public Learner<Q> {
 public:
  Base(const LearnerParams& p, Q& q, VisitCounts& visits)
      : p_(p), q_(q), visits_(visits), per_visit_(p.alpha->needs_visits()) {}

 protected:
  double alpha(const Transition& t, std::uint64_t episode) { return alpha(t, episode, visits_); }
  /// The step size of (s, a) in the table whose counts are `visits` (counted as one update).
  double alpha(const Transition& t, std::uint64_t episode, VisitCounts& visits) {
    if (!per_visit_) return p_.alpha->at(episode);
    return p_.alpha->at(episode,
                        visits.increment(static_cast<std::uint64_t>(t.s) * q_.num_actions() + t.a));
  }
  LearnerParams p_;
  Q& q_;
  VisitCounts& visits_;
  bool per_visit_;
};

template <class Q>
class SarsaLearner final : public Base<Q> {
 public:
  using Base<Q>::Base;
  void update(const Transition& t, std::uint64_t episode) override {
    sarsa_update(this->q_, t.s, t.a, t.reward, t.s2, t.a2, this->alpha(t, episode), this->p_.gamma,
                 t.terminal);
  }
};

template <class Q>
class QLearner final : public Base<Q> {
 public:
  using Base<Q>::Base;
  void update(const Transition& t, std::uint64_t episode) override {
    q_learning_update(this->q_, t.s, t.a, t.reward, t.s2, this->alpha(t, episode), this->p_.gamma,
                      t.terminal);
  }
  bool off_policy() const override { return true; }
};

template <class Q>
class OptimizedSarsaLearner final : public Base<Q> {
 public:
  OptimizedSarsaLearner(const LearnerParams& p, Q& q, VisitCounts& visits,
                        std::vector<Peer<Q>> peers)
      : Base<Q>(p, q, visits), peers_(std::move(peers)) {}
  void update(const Transition& t, std::uint64_t episode) override {
    const double own = this->alpha(t, episode);
    sarsa_update(this->q_, t.s, t.a, t.reward, t.s2, t.a2, own, this->p_.gamma, t.terminal);
    if (this->p_.beta <= 0.0) return;
    for (const Peer<Q>& peer : peers_) {
      // Per episode the step is the same for every table; per visit it is the peer's own.
      const double step = this->per_visit_ ? this->alpha(t, episode, *peer.visits) : own;
      sarsa_update(*peer.table, t.s, t.a, t.reward, t.s2, t.a2, this->p_.beta * step,
                   this->p_.gamma, t.terminal);
    }
  }

 private:
  std::vector<Peer<Q>> peers_;
};

/// TD(0) learns V of the behaviour policy; it acts on a Q table learned alongside by SARSA.
template <class Q>
class Td0Learner final : public Base<Q> {
 public:
  Td0Learner(const LearnerParams& p, Q& q, VisitCounts& visits, VTable& v, VisitCounts& v_visits)
      : Base<Q>(p, q, visits), v_(v), v_visits_(v_visits) {}
  void update(const Transition& t, std::uint64_t episode) override {
    sarsa_update(this->q_, t.s, t.a, t.reward, t.s2, t.a2, this->alpha(t, episode), this->p_.gamma,
                 t.terminal);
    const double alpha_v = this->per_visit_ ? this->p_.alpha->at(episode, v_visits_.increment(t.s))
                                            : this->p_.alpha->at(episode);
    td0_update(v_, t.s, t.reward, t.s2, alpha_v, this->p_.gamma, t.terminal);
  }

 private:
  VTable& v_;
  VisitCounts& v_visits_;
};

}  // namespace

template <class Q>
std::unique_ptr<Learner<Q>> make_learner(Algorithm algo, const LearnerParams& params, Q& q,
                                         VisitCounts& q_visits, std::vector<Peer<Q>> peers,
                                         VTable* v, VisitCounts* v_visits) {
  if (params.alpha == nullptr) throw std::invalid_argument("make_learner: no alpha schedule");
  switch (algo) {
    case Algorithm::Sarsa:
      return std::make_unique<SarsaLearner<Q>>(params, q, q_visits);
    case Algorithm::QLearning:
      return std::make_unique<QLearner<Q>>(params, q, q_visits);
    case Algorithm::OptimizedSarsa:
      return std::make_unique<OptimizedSarsaLearner<Q>>(params, q, q_visits, std::move(peers));
    case Algorithm::Td0:
      if (v == nullptr || v_visits == nullptr)
        throw std::invalid_argument("make_learner: td0 needs a V table");
      return std::make_unique<Td0Learner<Q>>(params, q, q_visits, *v, *v_visits);
    case Algorithm::SarsaLambda:
      throw std::invalid_argument(
          "sarsa-lambda is the linear learner over tile-coded state variables: it needs a "
          "feature environment (keepaway), not a table");
  }
  throw std::invalid_argument("make_learner: unknown algorithm");
}

template std::unique_ptr<Learner<QTable>> make_learner<QTable>(Algorithm, const LearnerParams&,
                                                               QTable&, VisitCounts&,
                                                               std::vector<Peer<QTable>>, VTable*,
                                                               VisitCounts*);
template std::unique_ptr<Learner<SparseQTable>> make_learner<SparseQTable>(
    Algorithm, const LearnerParams&, SparseQTable&, VisitCounts&, std::vector<Peer<SparseQTable>>,
    VTable*, VisitCounts*);

}  // namespace pitch::learning
