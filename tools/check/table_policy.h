// pitch::check table policies: the greedy action of every state a run's Q table learned about,
// for golden tables (`pitch check`) and table comparisons (`pitch diff`).
#pragma once

#include <cstdint>
#include <filesystem>
#include <utility>
#include <vector>

#include "learning/rollout.h"

namespace pitch::check {

/// (state, greedy action) of every state whose row differs from the table's initial value
/// (states never updated are left out), ascending; the greedy action is the first maximum.
std::vector<std::pair<std::uint64_t, int>> greedy_actions(const learning::AnyQTable& q);

/// Loads a run's table file (dense or sparse Q of `states` x `actions`); TableFileError.
learning::AnyQTable load_run_table(const std::filesystem::path& file, std::uint64_t states,
                                   std::uint64_t actions);

}  // namespace pitch::check
