// pitch run directory readers: the files `pitch train` writes, read back strictly for
// `pitch eval`, `pitch render` and `pitch report`. Any malformed file is a InputError naming it.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "worlds/world.h"

namespace pitch::runs {

/// metrics.csv as columns of numbers.
struct MetricsColumns {
  std::vector<std::string> names;                      ///< in file order
  std::map<std::string, std::vector<double>> columns;  ///< name -> one value per episode
  /// Rows (episodes).
  std::size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
  /// A column; InputError when missing.
  const std::vector<double>& at(const std::string& name) const;
};

/// A run directory as written by `pitch train`.
struct RunFiles {
  std::filesystem::path dir;
  worlds::World world;  ///< from config.yaml
  nlohmann::json summary;
  nlohmann::json manifest;
};

/// Reads config.yaml, summary.json and manifest.json of a run; InputError if `dir` is not a
/// complete run directory.
RunFiles read_run(const std::filesystem::path& dir);

/// Reads a metrics.csv; InputError naming file and line for a malformed row.
MetricsColumns read_metrics(const std::filesystem::path& path);

/// Parses a JSON file; InputError naming the file when it is not JSON.
nlohmann::json read_json(const std::filesystem::path& path);

}  // namespace pitch::runs
