// pitch::worlds loading: a world file, its `extends` chain and `--set` overrides, read
// strictly into a World. Every error is a ConfigError naming file, line, column and key path.
#pragma once

#include <string>
#include <vector>

#include "worlds/world.h"
#include "worlds/yaml_tree.h"

namespace pitch::worlds {

/// Reads `path` (following `extends`), applies `overrides` ("a.b.c=value", value as YAML)
/// in order, and validates the result. Throws ConfigError.
World load_world(const std::string& path, const std::vector<std::string>& overrides = {});

/// Reads a world from YAML text (for tests and tools); `name` labels errors.
World load_world_text(const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides = {});

/// Applies one "a.b.c=value" override to a tree; `index` is its 1-based position among the
/// overrides (the line in error marks). Throws ConfigError.
void apply_override(Value& root, const std::string& assignment, int index);

/// A one-screen human summary of a world (for `pitch validate`).
std::string describe(const World& world);

}  // namespace pitch::worlds
