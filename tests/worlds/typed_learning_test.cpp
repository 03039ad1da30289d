// The `learning` section and experiment.opponent.algo come out of the loader typed (enums of
// pitch::learning, parsed once with one spelling each); a bad spelling is a located error.
#include <gtest/gtest.h>

#include <string>

#include "learning/algorithm.h"
#include "learning/schedule.h"
#include "learning/trainer.h"
#include "worlds/learner_config.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

using learning::Algorithm;
using learning::ScheduleDecay;
using learning::TableKind;

const std::string kSource = PITCH_SOURCE_DIR;

World load(const std::string& text) {
  return load_world_text(text, "w.yaml");
}

/// The error message of loading `text`, or "" when it loads.
std::string error_of(const std::string& text) {
  try {
    load(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(TypedLearning, EveryAlgorithmSpellingLoadsAsItsEnum) {
  const std::pair<const char*, Algorithm> cases[] = {{"sarsa", Algorithm::Sarsa},
                                                     {"q-learning", Algorithm::QLearning},
                                                     {"optimized-sarsa", Algorithm::OptimizedSarsa},
                                                     {"td0", Algorithm::Td0}};
  for (const auto& [name, algo] : cases) {
    const World w = load(std::string("learning: {algo: ") + name + "}\n");
    EXPECT_EQ(w.learning.algo, algo) << name;
    EXPECT_EQ(to_learner_config(w.learning).algo, algo) << name;
    EXPECT_EQ(learning::to_string(algo), name);
    EXPECT_EQ(learning::algorithm_from_string(name), algo);
  }
  // sarsa-lambda (the linear learner) loads in keepaway (real-valued state) and, over unit
  // tiles, in the gridworlds and ball finding (tests/cli/sarsa_lambda_cli_test.cpp).
  const World k = load_world(kSource + "/worlds/keepaway_3v2.yaml", {"learning.algo=sarsa-lambda"});
  EXPECT_EQ(k.learning.algo, Algorithm::SarsaLambda);
  EXPECT_EQ(to_learner_config(k.learning).algo, Algorithm::SarsaLambda);
  EXPECT_EQ(learning::to_string(Algorithm::SarsaLambda), "sarsa-lambda");
  EXPECT_EQ(learning::algorithm_from_string("sarsa-lambda"), Algorithm::SarsaLambda);
  EXPECT_EQ(std::size(learning::kAlgorithmNames), std::size(cases) + 1);
}

TEST(TypedLearning, EveryTableSpellingLoadsAsItsEnum) {
  EXPECT_EQ(load("learning: {table: dense}\n").learning.table, TableKind::Dense);
  const World sparse = load("learning: {table: sparse}\n");
  EXPECT_EQ(sparse.learning.table, TableKind::Sparse);
  EXPECT_EQ(to_learner_config(sparse.learning).table, TableKind::Sparse);
}

TEST(TypedLearning, EveryScheduleDecayLoadsAsItsEnum) {
  const World constant = load("learning: {alpha: 0.3, epsilon: 0.2}\n");
  EXPECT_EQ(constant.learning.alpha.decay, ScheduleDecay::Constant);
  EXPECT_EQ(constant.learning.epsilon.decay, ScheduleDecay::Constant);
  EXPECT_EQ(to_learner_config(constant.learning).alpha.decay, ScheduleDecay::Constant);

  const World visits = load("learning: {alpha: visits}\n");
  EXPECT_EQ(visits.learning.alpha.decay, ScheduleDecay::Visits);
  EXPECT_EQ(to_learner_config(visits.learning).alpha.decay, ScheduleDecay::Visits);
  EXPECT_EQ(load("learning: {alpha: {decay: visits, end: 0.01}}\n").learning.alpha.decay,
            ScheduleDecay::Visits);

  const std::pair<const char*, ScheduleDecay> shapes[] = {
      {"linear", ScheduleDecay::Linear}, {"exponential", ScheduleDecay::Exponential}};
  for (const auto& [name, shape] : shapes) {
    const World w = load(std::string("learning:\n  alpha: {decay: ") + name +
                         ", start: 0.5, end: 0.1, episodes: 10}\n  epsilon: {decay: " + name +
                         ", start: 0.5, end: 0.05, episodes: 20}\n");
    EXPECT_EQ(w.learning.alpha.decay, shape) << name;
    EXPECT_EQ(w.learning.epsilon.decay, shape) << name;
    const learning::LearnerConfig c = to_learner_config(w.learning);
    EXPECT_EQ(c.alpha, w.learning.alpha) << name;  // a valid decay is kept as read
    EXPECT_EQ(c.epsilon, w.learning.epsilon) << name;
    EXPECT_EQ(learning::to_string(shape), name);
  }
  // A decay map without `decay` decays exponentially.
  EXPECT_EQ(
      load("learning: {epsilon: {start: 0.5, end: 0.05, episodes: 20}}\n").learning.epsilon.decay,
      ScheduleDecay::Exponential);
}

TEST(TypedLearning, OpponentAlgorithmLoadsAsItsEnum) {
  const World w =
      load_world(kSource + "/worlds/confrontation_2v2_tabular.yaml",
                 {"experiment.opponent.kind=learning", "experiment.opponent.algo=q-learning"});
  EXPECT_TRUE(w.confrontation.opponent_learns);
  EXPECT_EQ(w.confrontation.opponent_algo, Algorithm::QLearning);
  EXPECT_EQ(
      load_world(kSource + "/worlds/confrontation_2v2_tabular.yaml").confrontation.opponent_algo,
      Algorithm::Sarsa);
}

TEST(TypedLearning, BadSpellingsAreLocatedErrors) {
  EXPECT_EQ(error_of("learning: {algo: q_learning}\n"),
            "w.yaml:1:18: learning.algo: must be one of sarsa, q-learning, optimized-sarsa, td0, "
            "sarsa-lambda, got 'q_learning' (did you mean 'q-learning'?)");
  EXPECT_EQ(error_of("learning: {algo: qlearning}\n").rfind("w.yaml:1:18: learning.algo: ", 0), 0u);
  EXPECT_EQ(error_of("learning:\n  table: sparce\n"),
            "w.yaml:2:10: learning.table: must be one of dense, sparse, got 'sparce' (did you "
            "mean 'sparse'?)");
  EXPECT_EQ(error_of("learning: {epsilon: {decay: visits}}\n"),
            "w.yaml:1:29: learning.epsilon.decay: must be one of constant, linear, exponential, "
            "got 'visits'");
  EXPECT_EQ(error_of("learning: {alpha: {decay: linaer}}\n"),
            "w.yaml:1:27: learning.alpha.decay: must be one of constant, linear, exponential, "
            "visits, got 'linaer' (did you mean 'linear'?)");
  EXPECT_EQ(error_of("experiment:\n  kind: confrontation\n  opponent: {kind: learning, algo: "
                     "optimized_sarsa}\n")
                .rfind("w.yaml:3:36: experiment.opponent.algo: must be one of sarsa, q-learning, "
                       "optimized-sarsa, td0, sarsa-lambda, got 'optimized_sarsa' (did you mean "
                       "'optimized-sarsa'?)",
                       0),
            0u);
}

TEST(TypedLearning, DefaultsAreLearnerConfigs) {
  const learning::LearnerConfig want;
  // Every field (LearnerConfig's defaulted ==), so a setting added later cannot be missed.
  EXPECT_TRUE(to_learner_config(LearningDef{}) == want);
  // A world without a learning section has them too.
  EXPECT_TRUE(to_learner_config(load("name: w\n").learning) == want);
}

}  // namespace
}  // namespace pitch::worlds
