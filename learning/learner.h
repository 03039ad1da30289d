// pitch::learning learners: one actor's update rule over its own table, chosen once when the
// actor is made (AI-Toolbox's shape: the learner holds the table and hyperparameters; its update
// is one call). Step sizes come from the Schedule, per episode or per visit (1/n).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "learning/algorithm.h"
#include "learning/q_table.h"
#include "learning/schedule.h"
#include "learning/sparse_q_table.h"
#include "learning/v_table.h"
#include "learning/visit_counts.h"

namespace pitch::learning {

/// One experienced transition (s, a, r, s', a'); a' is the behaviour policy's next action
/// (meaningless when terminal).
struct Transition {
  std::uint32_t s = 0;
  std::uint32_t a = 0;
  double reward = 0.0;
  std::uint32_t s2 = 0;
  std::uint32_t a2 = 0;
  bool terminal = false;  ///< bootstrap 0
};

/// The hyperparameters a learner reads (owned by the trainer's config).
struct LearnerParams {
  const Schedule* alpha = nullptr;
  double gamma = 1.0;
  double beta = 1.0;
};

/// One actor's learning rule over table type Q (QTable or SparseQTable).
template <class Q>
class Learner {
 public:
  virtual ~Learner() = default;
  /// Applies `t`, made during 0-based episode `episode`, to the actor's table(s).
  virtual void update(const Transition& t, std::uint64_t episode) = 0;
  /// Whether the update ignores a' (Q-learning): the trainer then updates before it draws a'
  /// from the updated table; on-policy learners draw a' first and update with it.
  virtual bool off_policy() const { return false; }
};

/// A table optimized SARSA shares its experience with, and that table's own visit counts.
template <class Q>
struct Peer {
  Q* table = nullptr;
  VisitCounts* visits = nullptr;  ///< empty unless alpha is 1/n
};

/// The learner of `algo` over `q` (with visit counts `q_visits`, empty unless alpha is 1/n);
/// `peers` are the tables optimized SARSA shares with (others ignore them): each is updated with
/// beta times its own step size, under 1/n the count of its own updates of (s, a). `v` and
/// `v_visits` are TD(0)'s value table and its counts (null otherwise). The referenced objects
/// must outlive the learner.
template <class Q>
std::unique_ptr<Learner<Q>> make_learner(Algorithm algo, const LearnerParams& params, Q& q,
                                         VisitCounts& q_visits, std::vector<Peer<Q>> peers,
                                         VTable* v, VisitCounts* v_visits);

}  // namespace pitch::learning
