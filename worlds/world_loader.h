// pitch::worlds loading: a world file, its `extends` chain and `--set` overrides, read
// strictly into a World. Every error is a ConfigError naming file, line, column and key path.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "worlds/world.h"
#include "worlds/yaml_tree.h"

namespace pitch::worlds {

/// The longest `extends` chain: a world file and at most 7 bases.
inline constexpr int kMaxExtendsFiles = 8;
/// The largest `seed` (of a world, a sweep or `--seed`): 2^63 - 1.
inline constexpr std::int64_t kMaxSeed = INT64_MAX;

/// One override "key.path=value" (value as YAML) with where it came from, so that an error in it
/// blames its source: a `--set` flag (`--set:N:COL`, N its position among the --set overrides),
/// another command-line flag (`--episodes: training.episodes: ...`) or a position in a file
/// (a sweep's value).
struct Override {
  std::string assignment;
  /// Empty file: a `--set`, numbered among the --set overrides, columns within `assignment`.
  /// Otherwise every error in the override, its value included, is reported at `origin`.
  Mark origin;

  /// A `--set key.path=value`.
  static Override set(std::string assignment) { return {std::move(assignment), {}}; }
  /// An override a command-line flag stands for: `flag("--episodes", "training.episodes=5")`.
  static Override flag(const std::string& flag, std::string assignment) {
    return {std::move(assignment), {flag, 0, 0}};
  }
  /// An override written at `where` (e.g. a sweep file's value).
  static Override at(const Mark& where, std::string assignment) {
    return {std::move(assignment), where};
  }
};

/// Reads `path` (following `extends`), applies `overrides` ("a.b.c=value", value as YAML)
/// in order, and validates the result. Throws ConfigError.
World load_world(const std::string& path, const std::vector<std::string>& overrides = {});

/// Reads `path` like load_world with overrides that carry their source (Override); errors in a
/// flag's override name the flag. Throws ConfigError.
World load_world_labelled(const std::string& path, const std::vector<Override>& overrides);

/// Reads a world from YAML text (for tests and tools); `name` labels errors.
World load_world_text(const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides = {});

/// Applies one "a.b.c=value" override to a tree; `index` is its 1-based position among the
/// overrides (the line in error marks). Throws ConfigError.
void apply_override(Value& root, const std::string& assignment, int index);
/// Applies one override; `index` numbers it when it is a `--set` (origin.file empty).
void apply_override(Value& root, const Override& override_, int index);

/// A one-screen human summary of a world (for `pitch validate`).
std::string describe(const World& world);

}  // namespace pitch::worlds
