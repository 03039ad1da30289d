// pitch run directory readers: the files `pitch train` writes, read back strictly for
// `pitch eval`, `pitch render`, `pitch report` and `pitch sweep --resume`. Every malformed
// file, and every file that disagrees with another one of the same run, is an InputError
// naming the file with its line (CSV) or JSON pointer (JSON) and the reason.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/runs/results.h"
#include "worlds/world.h"

namespace pitch::runs {

/// metrics.csv as columns of numbers.
struct MetricsColumns {
  std::string path;                                    ///< the file, for messages
  std::vector<std::string> names;                      ///< in file order
  std::map<std::string, std::vector<double>> columns;  ///< name -> one value per episode
  /// Rows (episodes).
  std::size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
  /// A column; InputError naming the file when missing.
  const std::vector<double>& at(const std::string& name) const;
};

/// A run directory as written by `pitch train`, checked for consistency.
struct RunFiles {
  std::filesystem::path dir;
  worlds::World world;     ///< from config.yaml
  nlohmann::json summary;  ///< summary.json as read (the report picks figures by name)
  RunResult result;        ///< summary.json's typed figures
  nlohmann::json manifest;
  MetricsColumns metrics;  ///< metrics.csv, one row per episode of summary.json
};

/// Reads and cross-checks a finished run: manifest.json (a valid pitch run manifest whose
/// world hash is config.yaml's), config.yaml, summary.json (every figure of the world's kind
/// present and typed, result_from_json, and agreeing with config.yaml), metrics.csv (one row per
/// episode, episodes 1..N in order) and trajectories/ (the recorded episodes the run's command line
/// asked for, no others). InputError otherwise.
RunFiles read_run(const std::filesystem::path& dir);

/// Why `dir` is not a verifiably complete run ("" when read_run accepts it).
std::string run_problem(const std::filesystem::path& dir);

/// Reads a metrics.csv; InputError naming file and line for a malformed row.
MetricsColumns read_metrics(const std::filesystem::path& path);

/// Parses a JSON file (at most `max_bytes`); InputError naming the file, line and column when
/// it is not JSON.
nlohmann::json read_json(const std::filesystem::path& path,
                         std::uint64_t max_bytes = std::uint64_t{64} << 20);

/// Decisions a run made in each state of its q.qtable (its q.visits.csv, read_state_visits);
/// empty when the run has none (a run of a pitch before it was written).
std::map<std::uint64_t, std::uint64_t> run_state_visits(const RunFiles& run);

}  // namespace pitch::runs
