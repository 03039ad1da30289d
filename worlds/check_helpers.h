// pitch::worlds check helpers (internal to worlds/): finding keys of the resolved tree, blaming a
// problem on the first key present, and turning an environment's own validator into a located
// error. Used by experiment_checks.cpp and the kinds' checks (worlds/<kind>_kind.cpp).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "agents/ball_finding_def.h"
#include "worlds/config_error.h"
#include "worlds/yaml_tree.h"

namespace pitch::worlds {

/// The value at a key path of the tree, or nullptr.
const Value* at_path(const Value& tree, std::initializer_list<std::string_view> keys);

/// Where to blame a problem: a mark and its key path.
struct Blame {
  Mark mark;
  std::string path;
};

/// The first key present of `candidates` (path, keys), else `fallback`.
Blame blame(const Value& tree,
            std::initializer_list<std::pair<const char*, std::initializer_list<std::string_view>>>
                candidates,
            const Blame& fallback);

/// The areas of a grid of cells: cols x rows + 2 goals.
std::uint64_t areas_of(const agents::GridDef& g);

/// "40 x 40 grid".
std::string grid_text(const agents::GridDef& g);

/// Runs an environment's own validator; its std::invalid_argument becomes a located error.
template <class F>
void backstop(const Value& tree, const char* section, F&& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    const Value* v = at_path(tree, {section});
    throw ConfigError(v ? v->mark : tree.mark, section, e.what());
  }
}

}  // namespace pitch::worlds
