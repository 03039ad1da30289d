// The kind table of worlds/: one entry per experiment kind, in the order of ExperimentKind. Adding
// a kind: its enum value and definition in world.h, its reader (<kind>_reader.cpp), its functions
// (<kind>_kind.cpp, declared in kind_parts.h) and one entry here (docs/architecture.md).
#include "worlds/kind_table.h"

#include <cstdio>
#include <stdexcept>

#include "worlds/kind_parts.h"

namespace pitch::worlds {

const std::vector<KindEntry>& kind_entries() {
  static const std::vector<KindEntry> entries = {
      {.name = "none"},
      {.name = "gridworld",
       .read = read_gridworld_kind,
       .table_shape = gridworld_table_shape,
       .check = check_gridworld_kind,
       .unused_key = gridworld_unused_key,
       .describe = describe_gridworld,
       .physics = false,
       .unit_tiles = true},
      {.name = "ball_finding",
       .read = read_ball_finding_kind,
       .table_shape = ball_finding_table_shape,
       .check = check_ball_finding_kind,
       .unused_key = ball_finding_unused_key,
       .describe = describe_ball_finding,
       .unit_tiles = true},
      {.name = "shoot",
       .read = read_shoot_kind,
       .table_shape = shoot_table_shape,
       .check = check_shoot_kind,
       .unused_key = shoot_unused_key},
      {.name = "confrontation",
       .read = read_confrontation_kind,
       .table_shape = confrontation_table_shape,
       .check = check_confrontation_kind,
       .unused_key = confrontation_unused_key,
       .linear_features = true},
      {.name = "keepaway",
       .read = read_keepaway_kind,
       .check = check_keepaway_kind,
       .unused_key = keepaway_unused_key,
       .describe = describe_keepaway,
       .tables = false},
  };
  static_assert(static_cast<int>(ExperimentKind::kKeepaway) == 5, "one entry per ExperimentKind");
  return entries;
}

const KindEntry& kind_entry(const World& w) {
  const auto i = static_cast<std::size_t>(w.kind);
  if (i >= kind_entries().size()) throw std::logic_error("kind_entry: a kind without an entry");
  return kind_entries()[i];
}

const char* kind_name(ExperimentKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  return i < kind_entries().size() ? kind_entries()[i].name : "?";
}

void read_experiment(MapReader& experiment, World& w) {
  experiment.require("kind");
  std::vector<std::string> names;
  for (const KindEntry& k : kind_entries())
    if (k.read) names.emplace_back(k.name);
  const std::string kind = experiment.choice("kind", "", names);
  for (std::size_t i = 0; i < kind_entries().size(); ++i)
    if (kind == kind_entries()[i].name) {
      w.kind = static_cast<ExperimentKind>(i);
      kind_entries()[i].read(experiment, w);
    }
}

std::string not_used_by_kind(const World& w, const std::string& why) {
  return std::string("not used by kind '") + kind_name(w.kind) + "' (" + why + ")";
}

std::string algo_text(const World& w) {
  return "learning.algo '" + std::string(learning::to_string(w.learning.algo)) + "'";
}

std::string fixed_digits(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace pitch::worlds
