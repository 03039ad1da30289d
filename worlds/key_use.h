// pitch::worlds key use: nothing accepted is ignored. A key that a world may hold but that has no
// effect in this world's run (its experiment kind, its algorithm, its opponent) is refused with
// its mark, instead of being read and silently dropped.
#pragma once

#include <string>
#include <vector>

#include "worlds/world.h"
#include "worlds/world_loader.h"
#include "worlds/yaml_tree.h"

namespace pitch::worlds {

/// Throws ConfigError `FILE:LINE:COL: key.path: not used by ...` for the first key of `tree`
/// (the resolved world, after extends and overrides) that `world` does not use.
void refuse_unused_keys(const Value& tree, const World& world);

/// Every key path the readers accept in the world of `path` with `overrides` (its kind, its
/// robots, its cliff ranges), whether the file sets it or not, in reading order: the leaves
/// (`field.goal.width`, `teams.home.robots.0.start`, `learning.alpha`), not the maps that only
/// hold keys (`field.goal`). A key listed here is either used by this world's run or refused by
/// refuse_unused_keys; tests/worlds/key_walk_test.cpp checks that for every key and kind.
/// Loads the world like load_world_labelled (throws ConfigError).
std::vector<std::string> accepted_key_paths(const std::string& path,
                                            const std::vector<Override>& overrides = {});

}  // namespace pitch::worlds
