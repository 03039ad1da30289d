// Shared by fuzz_checkpoint and make_checkpoint_seeds: the small worlds a checkpoint is
// restored into, and the input format (a checkpoint.json followed by the generation's files).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "worlds/world.h"
#include "worlds/world_loader.h"

namespace pitch::fuzz {

/// Separates checkpoint.json and the files of a fuzz_checkpoint input; each file part is its
/// name, a newline, then its bytes.
inline constexpr const char* kFileSeparator = "\n#file\n";

/// The worlds a checkpoint input is restored into, picked by the input's first byte:
/// 0 cliff gridworld with SARSA, 1 the same with TD(0) and 1/n step sizes (V tables and visit
/// counts), 2 optimized SARSA with 2 entities (several tables and Rngs).
inline const pitch::worlds::World& checkpoint_world(int which) {
  static const std::vector<pitch::worlds::World> worlds = [] {
    const std::string path = std::string(PITCH_SOURCE_DIR) + "/worlds/gridworld/cliff.yaml";
    std::vector<pitch::worlds::World> w;
    w.push_back(pitch::worlds::load_world(path, {"training.episodes=5"}));
    w.push_back(pitch::worlds::load_world(
        path, {"training.episodes=5", "learning.algo=td0", "learning.alpha=visits"}));
    w.push_back(pitch::worlds::load_world(
        path, {"training.episodes=5", "learning.algo=optimized-sarsa", "learning.entities=2"}));
    return w;
  }();
  return worlds[static_cast<std::size_t>(which) % worlds.size()];
}

}  // namespace pitch::fuzz
