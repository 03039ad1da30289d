// pitch::check run differences (`pitch diff RUN_A RUN_B`): what differs between two runs of the
// same kind: configuration keys, per-episode figures (the first episode that differs and by how
// much), final figures, greedy paths (first divergence, edit distance, Frechet distance) and
// the tables' greedy actions (weighted by the decisions each run made in the differing states,
// from the runs' q.visits.csv), with an overlay image of both greedy paths.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pitch::check {

/// What differs.
struct RunDiff {
  bool identical = true;
  std::vector<std::string> lines;  ///< one finding per line, in the order above
  std::vector<std::filesystem::path> images;
};

/// Compares the runs in `a` and `b` (both read strictly, runs::read_run); writes the overlay
/// into `out` when it is not empty (the output-directory rule, kind "diff"). runs::InputError
/// for a directory that is not a run, or runs of different kinds. Wall-clock figures
/// (wall_seconds, decisions_per_second, physics_steps_per_second) are never compared.
RunDiff diff_runs(const std::filesystem::path& a, const std::filesystem::path& b,
                  const std::filesystem::path& out);

}  // namespace pitch::check
