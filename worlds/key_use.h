// pitch::worlds key use: nothing accepted is ignored. A key that a world may hold but that has no
// effect in this world's run (its experiment kind, its algorithm, its opponent) is refused with
// its mark, instead of being read and silently dropped.
#pragma once

#include "worlds/world.h"
#include "worlds/yaml_tree.h"

namespace pitch::worlds {

/// Throws ConfigError `FILE:LINE:COL: key.path: not used by ...` for the first key of `tree`
/// (the resolved world, after extends and overrides) that `world` does not use.
void refuse_unused_keys(const Value& tree, const World& world);

}  // namespace pitch::worlds
