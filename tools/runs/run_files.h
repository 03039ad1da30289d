// pitch run directory files shared by the subcommands that write runs:
// manifest.json, metrics.csv and summary.json (docs/file_formats.md describes them).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learning/trainer.h"
#include "worlds/world.h"

namespace pitch::runs {

/// The command line as one string (recorded in manifest.json).
std::string command_line(int argc, const char* const* argv);

/// manifest.json of a run: format "pitch-manifest", what "run", pitch version, git revision,
/// kind (`what`: "train", "simulate"), seed, command line, world and its hash.
nlohmann::json make_manifest(const worlds::World& world, const std::string& command,
                             const std::string& what);

/// Accumulates metrics.csv rows: episode, steps, return, success, epsilon, then the
/// environment's own columns, then (for several entities) the group means.
class MetricsTable {
 public:
  /// A table whose columns are fixed by the first record.
  explicit MetricsTable(bool group_columns) : group_columns_(group_columns) {}
  /// Appends one training episode.
  void add(const learning::EpisodeRecord& record);
  /// The CSV text, header included.
  const std::string& csv();
  /// Rows so far.
  std::size_t rows() const { return rows_; }

 private:
  bool group_columns_;
  std::string header_;
  std::string body_;
  std::string text_;
  std::size_t rows_ = 0;
};

/// JSON indented by 2, with flat lists (of numbers, or of short number lists) on one line.
std::string pretty_json(const nlohmann::json& json);

/// Writes JSON to a file atomically, pretty-printed.
void write_json(const std::filesystem::path& path, const nlohmann::json& json);

}  // namespace pitch::runs
