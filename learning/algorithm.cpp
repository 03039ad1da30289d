#include "learning/algorithm.h"

#include <stdexcept>
#include <string>

namespace pitch::learning {

std::string_view to_string(Algorithm algo) {
  switch (algo) {
    case Algorithm::Sarsa:
      return "sarsa";
    case Algorithm::QLearning:
      return "q_learning";
    case Algorithm::OptimizedSarsa:
      return "optimized_sarsa";
    case Algorithm::Td0:
      return "td0";
  }
  return "unknown";
}

Algorithm algorithm_from_string(std::string_view name) {
  if (name == "sarsa") return Algorithm::Sarsa;
  if (name == "q_learning" || name == "qlearning" || name == "q-learning")
    return Algorithm::QLearning;
  if (name == "optimized_sarsa" || name == "optimized-sarsa") return Algorithm::OptimizedSarsa;
  if (name == "td0") return Algorithm::Td0;
  throw std::invalid_argument("algo must be one of sarsa, q_learning, optimized_sarsa, td0 (got '" +
                              std::string(name) + "')");
}

std::string_view to_string(TableKind kind) {
  return kind == TableKind::Dense ? "dense" : "sparse";
}

TableKind table_kind_from_string(std::string_view name) {
  if (name == "dense") return TableKind::Dense;
  if (name == "sparse") return TableKind::Sparse;
  throw std::invalid_argument("table must be 'dense' or 'sparse' (got '" + std::string(name) +
                              "')");
}

}  // namespace pitch::learning
