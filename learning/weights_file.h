// pitch::learning weights files (`weights.lweights`): a LinearSarsaLambda's weight vector with
// what it was learned for, written atomically (atomic_file.h) and read back strictly.
//
// Layout, little-endian: magic "PITCHLW2" (8 bytes: "PITCHLW" and the format version); u32
// table_size; u32 tiles_per_point; u32 num_actions; u32 num_variables; u64 world_hash;
// table_size float64 weights, every one finite; u64 checksum (FNV-1a 64 of every byte before
// it, as table files have). Version 1 files (no checksum) are refused by their version.
#pragma once

#include <cstdint>
#include <filesystem>

#include "learning/linear_sarsa.h"

namespace pitch::learning {

/// Writes `learner`'s weights learned in the world of hash `world_hash` to `path`;
/// FileWriteError on failure.
void save_weights(const std::filesystem::path& path, const LinearSarsaLambda& learner,
                  std::uint64_t world_hash);

/// The format version this build writes and reads.
inline constexpr int kWeightsFormatVersion = 2;

/// Reads weights into `learner` (whose tile coding must match the file's sizes) and returns
/// the file's world hash; TableFileError naming the path for a missing file, one that is not a
/// regular file (a FIFO, device or directory: refused before opening, learning/input_file.h),
/// a size other than the tile coding's (checked before reading), a foreign or old-version
/// magic, a checksum mismatch, a non-finite weight or mismatched sizes. `learner` is
/// unchanged when it throws.
std::uint64_t load_weights(const std::filesystem::path& path, LinearSarsaLambda& learner);

}  // namespace pitch::learning
