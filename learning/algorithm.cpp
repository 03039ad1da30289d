#include "learning/algorithm.h"

#include <stdexcept>
#include <string>

namespace pitch::learning {

std::string_view to_string(Algorithm algo) {
  return name_in(algorithm_names(), algo);
}

Algorithm algorithm_from_string(std::string_view name) {
  if (const auto algo = value_in(algorithm_names(), name)) return *algo;
  throw std::invalid_argument("algo must be one of " + name_list(algorithm_names()) + " (got '" +
                              std::string(name) + "')");
}

std::string_view to_string(TableKind kind) {
  return name_in(table_kind_names(), kind);
}

TableKind table_kind_from_string(std::string_view name) {
  if (const auto kind = value_in(table_kind_names(), name)) return *kind;
  throw std::invalid_argument("table must be one of " + name_list(table_kind_names()) + " (got '" +
                              std::string(name) + "')");
}

}  // namespace pitch::learning
