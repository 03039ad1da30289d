// pitch::learning: the learning algorithms and table kinds, and their one spelling each.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "learning/names.h"

namespace pitch::learning {

/// A tabular learning algorithm.
/// SarsaLambda is the linear learner (LinearSarsaLambda over tile-coded state variables): it
/// runs only on a FeatureEnvironment (keepaway), never on a table.
enum class Algorithm : std::uint32_t {
  Sarsa = 0,
  QLearning = 1,
  OptimizedSarsa = 2,
  Td0 = 3,
  SarsaLambda = 4
};

/// Storage of a Q table.
enum class TableKind : std::uint32_t { Dense = 0, Sparse = 1 };

/// The one spelling of every algorithm (world files, `--algo`, summaries, run directories).
inline constexpr Named<Algorithm> kAlgorithmNames[] = {
    {Algorithm::Sarsa, "sarsa"},
    {Algorithm::QLearning, "q-learning"},
    {Algorithm::OptimizedSarsa, "optimized-sarsa"},
    {Algorithm::Td0, "td0"},
    {Algorithm::SarsaLambda, "sarsa-lambda"}};
/// The one spelling of every table kind.
inline constexpr Named<TableKind> kTableKindNames[] = {{TableKind::Dense, "dense"},
                                                       {TableKind::Sparse, "sparse"}};

/// The algorithms' names as a span.
constexpr std::span<const Named<Algorithm>> algorithm_names() {
  return kAlgorithmNames;
}
/// The table kinds' names as a span.
constexpr std::span<const Named<TableKind>> table_kind_names() {
  return kTableKindNames;
}

/// The name of `algo` in kAlgorithmNames ("sarsa", "q-learning", "optimized-sarsa", "td0",
/// "sarsa-lambda").
std::string_view to_string(Algorithm algo);
/// Parses a name of kAlgorithmNames; throws std::invalid_argument listing them.
Algorithm algorithm_from_string(std::string_view name);
/// "dense", "sparse".
std::string_view to_string(TableKind kind);
/// Parses "dense" / "sparse"; throws std::invalid_argument otherwise.
TableKind table_kind_from_string(std::string_view name);

}  // namespace pitch::learning
