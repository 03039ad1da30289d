// pitch::check greedy policies of finished runs, as `pitch check` and `pitch diff` compare
// them: the greedy area path, the greedy trajectory, the table's greedy actions.
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "sim/types.h"
#include "tools/runs/run_reader.h"

namespace pitch::check {

/// The greedy area path of a ball-finding run, or a gridworld's cells as row * cols + col;
/// empty for other kinds.
std::vector<std::int64_t> greedy_areas(const runs::RunFiles& run);

/// The greedy trajectory of a ball-finding run (agent positions of trajectories/greedy.csv,
/// metres), or the cell centres of a gridworld's greedy path.
std::vector<sim::Vec2> greedy_points(const runs::RunFiles& run);

/// (state, greedy action) of the states the run's q.qtable learned about (runs::greedy_actions).
std::vector<std::pair<std::uint64_t, int>> run_greedy_actions(const runs::RunFiles& run);

/// States whose greedy action differs between two ascending (state, action) lists; a state in
/// one list only counts too.
std::vector<std::uint64_t> differing_states(const std::vector<std::pair<std::uint64_t, int>>& a,
                                            const std::vector<std::pair<std::uint64_t, int>>& b);

/// The decisions of `visits` made in `states`, and all of its decisions.
struct VisitShare {
  std::uint64_t in = 0;
  std::uint64_t total = 0;
  /// in / total (0 when there are none).
  double share() const {
    return total ? static_cast<double>(in) / static_cast<double>(total) : 0.0;
  }
};
VisitShare visit_share(const std::map<std::uint64_t, std::uint64_t>& visits,
                       const std::vector<std::uint64_t>& states);

}  // namespace pitch::check
