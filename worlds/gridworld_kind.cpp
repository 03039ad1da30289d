// Kind gridworld in worlds/: its reader's entry, its table, its checks, its summary.
#include <string>

#include "learning/gridworld.h"
#include "worlds/check_helpers.h"
#include "worlds/kind_parts.h"
#include "worlds/section_readers.h"

namespace pitch::worlds {

void read_gridworld_kind(MapReader& experiment, World& w) {
  read_gridworld(experiment, w.gridworld);
}

TableShape gridworld_table_shape(const World& w) {
  TableShape t;
  t.states =
      static_cast<std::uint64_t>(w.gridworld.rows) * static_cast<std::uint64_t>(w.gridworld.cols);
  t.actions = 4;
  t.grid =
      std::to_string(w.gridworld.rows) + " x " + std::to_string(w.gridworld.cols) + " gridworld";
  return t;
}

void check_gridworld_kind(const World& w, const Value& tree) {
  backstop(tree, "experiment", [&] { learning::validate(w.gridworld); });
}

/// The physics sections are refused by key_use.cpp as a whole (KindEntry::physics).
std::string gridworld_unused_key(const World& w, std::string_view path) {
  if (path == "evaluation.placements")
    return not_used_by_kind(
        w, "its greedy path starts from the fixed start; pitch eval RUN evaluates it");
  return "";
}

void describe_gridworld(const World& w, std::ostream& o) {
  const auto& g = w.gridworld;
  int windy = 0;
  for (int x : g.wind) windy += x != 0;
  o << "grid       " << g.rows << " rows x " << g.cols << " cols, start [" << g.start.row << ", "
    << g.start.col << "], goal [" << g.goal.row << ", " << g.goal.col << "]\n";
  o << "           " << windy << " windy columns, " << g.cliff.size()
    << " cliff cells, rewards step " << g.step_reward << " cliff " << g.cliff_reward
    << (g.cliff_returns_to_start ? ", cliff returns to start" : ", cliff ends the episode")
    << ", at most " << g.max_steps << " steps\n";
}

}  // namespace pitch::worlds
