// The update rules on a two-state MDP whose values are computed by hand.
#include "learning/updates.h"

#include <gtest/gtest.h>

#include <vector>

#include "learning/learner.h"
#include "learning/q_table.h"
#include "learning/sparse_q_table.h"

namespace pitch::learning {
namespace {

TEST(Td0Update, MatchesHandComputation) {
  VTable v(2);
  v(0) = 1.0f;
  v(1) = 4.0f;
  // delta = 2 + 0.9 * 4 - 1 = 4.6; V(0) = 1 + 0.5 * 4.6 = 3.3
  EXPECT_NEAR(td0_update(v, 0, 2.0, 1, 0.5, 0.9, false), 4.6, 1e-6);
  EXPECT_NEAR(v(0), 3.3, 1e-6);
  EXPECT_FLOAT_EQ(v(1), 4.0f);
  // Terminal: bootstrap 0. delta = 3 - 4 = -1; V(1) = 4 - 0.25 = 3.75
  EXPECT_NEAR(td0_update(v, 1, 3.0, 0, 0.25, 0.9, true), -1.0, 1e-6);
  EXPECT_NEAR(v(1), 3.75, 1e-6);
}

TEST(QLearningUpdate, BootstrapsOnTheMaxOfTheNextState) {
  QTable q(2, 2);
  q(1, 0) = 2.0f;
  q(1, 1) = 6.0f;
  // delta = 1 + 0.5 * 6 - 0 = 4; Q(0,1) = 0.1 * 4 = 0.4
  EXPECT_NEAR(q_learning_update(q, 0, 1, 1.0, 1, 0.1, 0.5, false), 4.0, 1e-6);
  EXPECT_NEAR(q(0, 1), 0.4, 1e-6);
  EXPECT_FLOAT_EQ(q(0, 0), 0.0f);
  // Terminal: delta = 1 - 0.4 = 0.6; Q(0,1) = 0.4 + 0.06 = 0.46
  EXPECT_NEAR(q_learning_update(q, 0, 1, 1.0, 1, 0.1, 0.5, true), 0.6, 1e-6);
  EXPECT_NEAR(q(0, 1), 0.46, 1e-6);
}

TEST(SarsaUpdate, BootstrapsOnTheNextActionTaken) {
  QTable q(2, 2);
  q(1, 0) = 2.0f;
  q(1, 1) = 6.0f;
  // a' = 0: delta = 1 + 0.5 * 2 - 0 = 2; Q(0,1) = 0.1 * 2 = 0.2 (Q-learning would give 0.4)
  EXPECT_NEAR(sarsa_update(q, 0, 1, 1.0, 1, 0, 0.1, 0.5, false), 2.0, 1e-6);
  EXPECT_NEAR(q(0, 1), 0.2, 1e-6);
  // Terminal: Q(1,1) += 1 * (2 - 6) -> 2
  EXPECT_NEAR(sarsa_update(q, 1, 1, 2.0, 0, 1, 1.0, 0.5, true), -4.0, 1e-6);
  EXPECT_FLOAT_EQ(q(1, 1), 2.0f);
}

TEST(SarsaUpdate, TwoEpisodesOfTheChainByHand) {
  // alpha 0.5, gamma 1, always action 0: rewards 1 then 2.
  QTable q(2, 1);
  for (int episode = 0; episode < 2; ++episode) {
    sarsa_update(q, 0, 0, 1.0, 1, 0, 0.5, 1.0, false);
    sarsa_update(q, 1, 0, 2.0, 0, 0, 0.5, 1.0, true);
  }
  // Ep 1: Q0 = 0.5 * (1 + 0) = 0.5; Q1 = 0.5 * 2 = 1.
  // Ep 2: Q0 = 0.5 + 0.5 * (1 + 1 - 0.5) = 1.25; Q1 = 1 + 0.5 * (2 - 1) = 1.5.
  EXPECT_NEAR(q(0, 0), 1.25, 1e-6);
  EXPECT_NEAR(q(1, 0), 1.5, 1e-6);
}

TEST(OptimizedSarsaLearner, SharesWithPeersWithWeightBeta) {
  QTable own(2, 2), peer_a(2, 2), peer_b(2, 2);
  own(1, 0) = 2.0f;
  peer_a(1, 0) = 4.0f;  // each peer bootstraps on its own values
  peer_b(0, 1) = 1.0f;
  VisitCounts none, none_a, none_b;
  const Schedule alpha = Schedule::alpha(0.1);
  auto learner = make_learner<QTable>(Algorithm::OptimizedSarsa, {&alpha, 0.5, 0.5}, own, none,
                                      {{&peer_a, &none_a}, {&peer_b, &none_b}}, nullptr, nullptr);
  // own: delta = 1 + 0.5*2 - 0 = 2, Q = 0.1*2 = 0.2 (plain SARSA, alpha 0.1)
  // peer_a: step 0.1*0.5 = 0.05, delta = 1 + 0.5*4 - 0 = 3, Q = 0.15
  // peer_b: delta = 1 + 0 - 1 = 0, Q stays 1
  learner->update({0, 1, 1.0, 1, 0, false}, 0);
  EXPECT_NEAR(own(0, 1), 0.2, 1e-6);
  EXPECT_NEAR(peer_a(0, 1), 0.15, 1e-6);
  EXPECT_NEAR(peer_b(0, 1), 1.0, 1e-6);
  // Terminal transition: bootstrap 0 for everyone. peer_a(1,1): 0.05 * (3 - 0) = 0.15.
  learner->update({1, 1, 3.0, 0, 0, true}, 0);
  EXPECT_NEAR(own(1, 1), 0.3, 1e-6);
  EXPECT_NEAR(peer_a(1, 1), 0.15, 1e-6);
  EXPECT_NEAR(peer_b(1, 1), 0.15, 1e-6);
}

TEST(OptimizedSarsaLearner, BetaZeroLeavesPeersAlone) {
  QTable own(2, 2), peer(2, 2);
  VisitCounts none, none_peer;
  const Schedule alpha = Schedule::alpha(0.5);
  auto learner = make_learner<QTable>(Algorithm::OptimizedSarsa, {&alpha, 1.0, 0.0}, own, none,
                                      {{&peer, &none_peer}}, nullptr, nullptr);
  learner->update({0, 0, 5.0, 1, 0, false}, 0);
  EXPECT_NEAR(own(0, 0), 2.5, 1e-6);
  EXPECT_FLOAT_EQ(peer(0, 0), 0.0f);
}

TEST(OptimizedSarsaLearner, APeerStepsWithItsOwnVisitCount) {
  // 1/n step sizes, beta 0.5: the peer has seen (0, 0) three times already, the actor never.
  // The actor's step is 1/1 (its first visit), the peer's beta * 1/4 (its fourth update), not
  // beta * 1/1 from the actor's count.
  QTable own(2, 2), peer(2, 2);
  VisitCounts own_visits(4, false, 1 << 20), peer_visits(4, false, 1 << 20);
  for (int i = 0; i < 3; ++i) peer_visits.increment(0);
  const Schedule alpha = Schedule::visit_count(0.0);
  auto learner = make_learner<QTable>(Algorithm::OptimizedSarsa, {&alpha, 1.0, 0.5}, own,
                                      own_visits, {{&peer, &peer_visits}}, nullptr, nullptr);
  learner->update({0, 0, 8.0, 1, 0, true}, 0);
  EXPECT_NEAR(own(0, 0), 8.0, 1e-6);               // 1/1 * 8
  EXPECT_NEAR(peer(0, 0), 0.5 * 8.0 / 4.0, 1e-6);  // 0.5 * 1/4 * 8 = 1
  EXPECT_EQ(own_visits.count(0), 1u);
  EXPECT_EQ(peer_visits.count(0), 4u);
}

TEST(Updates, SparseTableGivesTheSameValuesAsDense) {
  QTable dense(2, 2);
  SparseQTable sparse(2, 2);
  for (int i = 0; i < 5; ++i) {
    sarsa_update(dense, 0, 1, 1.0, 1, 0, 0.3, 0.9, false);
    sarsa_update(sparse, 0, 1, 1.0, 1, 0, 0.3, 0.9, false);
    q_learning_update(dense, 1, i % 2, 2.0, 0, 0.3, 0.9, i == 4);
    q_learning_update(sparse, 1, i % 2, 2.0, 0, 0.3, 0.9, i == 4);
  }
  for (std::uint32_t s = 0; s < 2; ++s)
    for (std::uint32_t a = 0; a < 2; ++a) EXPECT_FLOAT_EQ(dense(s, a), sparse.value(s, a));
}

}  // namespace
}  // namespace pitch::learning
