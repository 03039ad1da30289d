// pitch::learning weights files (`weights.lweights`): a LinearSarsaLambda's weight vector with
// what it was learned for, written atomically (atomic_file.h) and read back strictly.
//
// Layout, little-endian: magic "PITCHLW1" (8 bytes); u32 table_size; u32 tiles_per_point;
// u32 num_actions; u32 num_variables; u64 world_hash; table_size float64 weights.
#pragma once

#include <cstdint>
#include <filesystem>

#include "learning/linear_sarsa.h"

namespace pitch::learning {

/// Writes `learner`'s weights learned in the world of hash `world_hash` to `path`;
/// FileWriteError on failure.
void save_weights(const std::filesystem::path& path, const LinearSarsaLambda& learner,
                  std::uint64_t world_hash);

/// Reads weights into `learner` (whose tile coding must match the file's sizes) and returns
/// the file's world hash; TableFileError naming the path for a missing, short, foreign or
/// mismatched file.
std::uint64_t load_weights(const std::filesystem::path& path, LinearSarsaLambda& learner);

}  // namespace pitch::learning
