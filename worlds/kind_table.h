// pitch::worlds kind table: everything worlds/ does differently per experiment kind, one entry per
// kind (kind_table.cpp; the kind's functions in worlds/<kind>_kind.cpp and its reader in
// worlds/<kind>_reader.cpp). The loader, the cross-section checks, key use and `pitch validate`'s
// summary look a world's kind up here instead of switching on it.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "worlds/map_reader.h"
#include "worlds/world.h"
#include "worlds/yaml_tree.h"

namespace pitch::worlds {

/// The learner's table for a world (0 states: none).
struct TableShape {
  std::uint64_t states = 0;
  std::uint64_t actions = 0;
  std::string grid;  ///< "40 x 40 grid" / "7 x 10 gridworld"
};

/// What worlds/ knows of one experiment kind.
struct KindEntry {
  const char* name;  ///< experiment.kind in world files: the one spelling of the kind
  /// Reads the `experiment` section into the world's definition of the kind (null: kind none).
  void (*read)(MapReader& experiment, World& w) = nullptr;
  /// The dense table the kind's learners allocate (none: keepaway's tile weights, kind none).
  TableShape (*table_shape)(const World& w) = nullptr;
  /// The kind's own load-time checks, with marks from the resolved tree (throws ConfigError).
  void (*check)(const World& w, const Value& tree) = nullptr;
  /// Why key `path` is not used by a world of this kind ("" when the kind has no objection; the
  /// rules of key_use.cpp then decide).
  std::string (*unused_key)(const World& w, std::string_view path) = nullptr;
  /// The kind's lines of `pitch validate`'s summary (after "experiment ...").
  void (*describe)(const World& w, std::ostream& out) = nullptr;
  bool physics = true;      ///< the world has a physics part (sim::WorldDef, its sections)
  bool tables = true;       ///< its learners are tabular (keepaway: tile-coded weights)
  bool unit_tiles = false;  ///< sarsa-lambda may learn it over the unit tiles of its state index
  /// sarsa-lambda may learn it over the kind's own continuous features (team play:
  /// agents/team_features.h)
  bool linear_features = false;
};

/// Every kind, in the order of the enum of World::kind (kind none first).
const std::vector<KindEntry>& kind_entries();

/// The entry of the world's kind.
const KindEntry& kind_entry(const World& w);

/// "not used by kind 'keepaway' (why)": a key a kind refuses (KindEntry::unused_key).
std::string not_used_by_kind(const World& w, const std::string& why);

/// "learning.algo 'sarsa'": the learner a key is not used by.
std::string algo_text(const World& w);

/// `x` with `digits` decimals ("%.*f"), for the summaries of KindEntry::describe.
std::string fixed_digits(double x, int digits = 3);

/// Reads `experiment.kind` (required) and the rest of the section by that kind's reader, setting
/// `w.kind` and the kind's definition in `w`. Does not finish the reader.
void read_experiment(MapReader& experiment, World& w);

}  // namespace pitch::worlds
