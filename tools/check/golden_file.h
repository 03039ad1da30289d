// pitch golden files (`pitch check`): a greedy area path, a greedy trajectory or a table's
// greedy actions, as small diffable text that records the pitch version, world hash and seed it
// came from (docs/checks.md has the format). Read strictly: InputError "<file>:<line>: <why>".
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/types.h"

namespace pitch::check {

/// The largest |x| or |y| of a golden trajectory's point, metres: no field is larger.
inline constexpr double kMaxGoldenCoordinate = 1000.0;

/// What a golden holds.
enum class GoldenType { kPath, kTrajectory, kTable };

/// "path", "trajectory", "table".
const char* golden_type_name(GoldenType type);

/// One golden file.
struct Golden {
  GoldenType type = GoldenType::kPath;
  std::string pitch_version;
  std::string world;  ///< the world's name
  /// Content hash of the world the check names, loaded with the seed alone (its file and
  /// `extends` chain, without the check's `set`): a golden of another world is refused.
  std::uint64_t world_hash = 0;
  /// Content hash of the run's config.yaml (the check's `set` applied): when it differs, the
  /// golden is still compared (the check's conditions changed) and the change is named.
  std::uint64_t run_hash = 0;
  std::uint64_t seed = 0;
  std::string source;              ///< the check that wrote it ("<file> <check>")
  std::vector<std::int64_t> path;  ///< kPath: areas (gridworld: row * cols + col)
  /// kPath: the cols x rows grid its areas number (0 x 0 in format 1 files: not recorded).
  int grid_cols = 0, grid_rows = 0;
  /// kPath of a gridworld: the greedy path's return (the `return:` line; what `allow:
  /// equal_cost` compares), absent in ball finding and in goldens recorded before it existed.
  std::optional<double> greedy_return;
  std::vector<sim::Vec2> trajectory;      ///< kTrajectory: the agent's positions, metres
  std::uint64_t states = 0, actions = 0;  ///< kTable: its dimensions
  std::vector<std::pair<std::uint64_t, int>> greedy_actions;  ///< kTable: (state, action)
};

/// The file's text (positions with 0.1 mm resolution).
std::string golden_text(const Golden& golden);

/// Reads a golden of `type`; InputError naming the file and line for anything malformed, for
/// another type or another format version, a trajectory of no points or with a point beyond
/// kMaxGoldenCoordinate, an empty path or an area beyond the path's grid.
Golden read_golden(const std::filesystem::path& path, GoldenType type);

/// Whether `a` and `b` hold the same content (headers' version and source aside).
bool same_golden_content(const Golden& a, const Golden& b);

}  // namespace pitch::check
