#include "learning/table_errors.h"

namespace pitch::learning {

namespace {
std::string too_large_message(const std::string& kind, std::uint64_t states, std::uint64_t actions,
                              std::uint64_t bytes, std::uint64_t limit) {
  std::string need = bytes == UINT64_MAX ? std::string("more than 2^64") : std::to_string(bytes);
  return kind + " of " + std::to_string(states) + " states x " + std::to_string(actions) +
         " actions needs " + need + " bytes, over the limit of " + std::to_string(limit) +
         " bytes (max_table_bytes)";
}
}  // namespace

TableTooLarge::TableTooLarge(const std::string& kind, std::uint64_t states, std::uint64_t actions,
                             std::uint64_t bytes, std::uint64_t limit)
    : std::runtime_error(too_large_message(kind, states, actions, bytes, limit)),
      bytes_(bytes),
      limit_(limit) {}

TableFileError::TableFileError(const std::string& path, const std::string& reason)
    : std::runtime_error("table file '" + path + "': " + reason), path_(path), reason_(reason) {}

}  // namespace pitch::learning
