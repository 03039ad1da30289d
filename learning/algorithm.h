// pitch::learning: the learning algorithms and table kinds, by name.
#pragma once

#include <cstdint>
#include <string_view>

namespace pitch::learning {

/// A tabular learning algorithm.
enum class Algorithm : std::uint32_t { Sarsa = 0, QLearning = 1, OptimizedSarsa = 2, Td0 = 3 };

/// Storage of a Q table.
enum class TableKind : std::uint32_t { Dense = 0, Sparse = 1 };

/// "sarsa", "q_learning", "optimized_sarsa", "td0".
std::string_view to_string(Algorithm algo);
/// Parses the names of to_string(Algorithm) (also "qlearning", "q-learning", "optimized-sarsa");
/// throws std::invalid_argument listing the accepted names.
Algorithm algorithm_from_string(std::string_view name);
/// "dense", "sparse".
std::string_view to_string(TableKind kind);
/// Parses "dense" / "sparse"; throws std::invalid_argument otherwise.
TableKind table_kind_from_string(std::string_view name);

}  // namespace pitch::learning
