// pitch::runs state visits files: how many decisions a run's actors made in each state, written
// beside each Q table (`q.qtable` -> `q.visits.csv`), so table comparisons (`pitch diff`) can
// weigh a state by how often it was acted in. CSV "state,visits", non-zero states ascending.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "learning/visit_counts.h"

namespace pitch::runs {

/// The state visits file of the table file `table_name` ("q.qtable" -> "q.visits.csv").
std::string state_visits_name(const std::string& table_name);

/// The file's text for `visits`.
std::string state_visits_text(const learning::VisitCounts& visits);

/// Reads a state visits file of a table of `states` states: state -> visits (non-zero only).
/// InputError "<file>:<line>: <why>" for a bad header, a malformed row, a state out of range,
/// a repeated or unordered state, or a zero count.
std::map<std::uint64_t, std::uint64_t> read_state_visits(const std::filesystem::path& file,
                                                         std::uint64_t states);

}  // namespace pitch::runs
