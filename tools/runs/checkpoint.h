// pitch training checkpoints: everything a run needs to continue bit-identically after an
// interruption, in files named checkpoint* inside the run directory (docs/reliability.md).
//
// One checkpoint is a generation of files "checkpoint-<episode>.*" (tables, visit counts,
// metrics so far) followed by checkpoint.json, written last: it names the generation's files
// with their sizes and FNV-1a 64 hashes, so a generation is only ever taken as complete once
// checkpoint.json points at it. Every file goes through the one atomic writer
// (learning/atomic_file.h: temp + fsync + rename + directory fsync); the previous generation is
// deleted only after the new checkpoint.json is in place.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "learning/table_file.h"
#include "learning/trainer.h"

namespace pitch::runs {

/// The checkpoint manifest's file name (written last).
inline constexpr const char* kCheckpointFile = "checkpoint.json";

/// The scalar part of a checkpoint (checkpoint.json), besides the trainer's tables.
struct CheckpointMeta {
  std::uint64_t episodes = 0;          ///< the run's total episodes
  std::uint64_t world_hash = 0;        ///< content hash of config.yaml's world
  std::uint64_t successes = 0;         ///< successful episodes so far
  std::uint64_t checkpoint_every = 0;  ///< the run's checkpoint interval (0: signals only)
  nlohmann::json options;              ///< the command line's experiment options
  nlohmann::json experiment;           ///< Experiment::save_state()
};

/// A checkpoint as read back: its meta, the trainer state and the metrics.csv text so far.
struct Checkpoint {
  CheckpointMeta meta;
  learning::TrainerState trainer;
  std::string metrics_csv;
  nlohmann::json manifest;  ///< checkpoint.json itself
};

/// Writes a checkpoint of `trainer` (at an episode boundary) into `dir`: tables with `info`,
/// visit counts, the metrics text, then checkpoint.json; removes the previous generation.
/// On failure throws std::runtime_error saying which file failed and that the previous
/// checkpoint (if any) is kept; files of the failed generation are removed.
void write_checkpoint(const std::filesystem::path& dir, learning::Trainer& trainer,
                      const learning::TableInfo& info, const CheckpointMeta& meta,
                      const std::string& metrics_csv);

/// Whether `dir` holds a checkpoint.json.
bool has_checkpoint(const std::filesystem::path& dir);

/// Reads checkpoint.json and the metrics text and verifies every file it names (size and
/// hash); InputError naming the file when anything is missing or corrupt.
Checkpoint read_checkpoint(const std::filesystem::path& dir);

/// Loads the checkpoint's tables and visit counts into `trainer` (built with the run's config)
/// and sets its state; InputError when they do not fit.
void restore_checkpoint(const std::filesystem::path& dir, const Checkpoint& checkpoint,
                        learning::Trainer& trainer);

/// Removes checkpoint.json, every checkpoint-* file and leftover temporary files of `dir`
/// except those of the generation checkpoint.json names when `keep_current`.
void remove_checkpoint_files(const std::filesystem::path& dir, bool keep_current);

}  // namespace pitch::runs
