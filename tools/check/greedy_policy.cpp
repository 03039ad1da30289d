#include "tools/check/greedy_policy.h"

#include "tools/check/path_compare.h"
#include "tools/check/path_overlay.h"
#include "tools/check/table_policy.h"
#include "tools/report/report_kinds.h"
#include "tools/runs/trajectory_file.h"

namespace pitch::check {

using report::GridPaths;
using report::report_kind;

std::vector<std::int64_t> greedy_areas(const runs::RunFiles& run) {
  if (const auto* b = std::get_if<runs::BallFindingResult>(&run.result.kind))
    return b->greedy_area_path;
  std::vector<std::int64_t> out;
  if (const auto* g = std::get_if<runs::GridworldResult>(&run.result.kind))
    for (const auto& [r, c] : g->greedy_path)
      out.push_back(static_cast<std::int64_t>(r) * run.world.gridworld.cols + c);
  return out;
}

std::vector<sim::Vec2> greedy_points(const runs::RunFiles& run) {
  if (const GridPaths* paths = report_kind(run.world).paths; paths && paths->physical)
    return positions(runs::read_trajectory(run.dir / "trajectories" / "greedy.csv").agent);
  return area_centres(run.world, greedy_areas(run));
}

std::vector<std::pair<std::uint64_t, int>> run_greedy_actions(const runs::RunFiles& run) {
  return greedy_actions(
      load_run_table(run.dir / "q.qtable", run.result.states, run.result.actions));
}

/// States whose greedy action differs between two (state, action) lists (a state in one only
/// counts too).
std::vector<std::uint64_t> differing_states(const std::vector<std::pair<std::uint64_t, int>>& a,
                                            const std::vector<std::pair<std::uint64_t, int>>& b) {
  std::vector<std::uint64_t> out;
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) {
      out.push_back(a[i++].first);
    } else if (i == a.size() || b[j].first < a[i].first) {
      out.push_back(b[j++].first);
    } else {
      if (a[i].second != b[j].second) out.push_back(a[i].first);
      ++i;
      ++j;
    }
  }
  return out;
}

VisitShare visit_share(const std::map<std::uint64_t, std::uint64_t>& visits,
                       const std::vector<std::uint64_t>& states) {
  VisitShare v;
  for (const auto& [s, n] : visits) v.total += n;
  for (const std::uint64_t s : states) {
    const auto it = visits.find(s);
    if (it != visits.end()) v.in += it->second;
  }
  return v;
}

}  // namespace pitch::check
