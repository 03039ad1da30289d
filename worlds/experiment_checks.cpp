// Checks of a whole world that need more than one section (the experiment and the learner), made
// at load with the key's mark, so that nothing the environments or the trainer would refuse later
// reaches train time: the table size against learning.max_table_mb, what sarsa-lambda's unit
// tiles cannot do, the kind's own checks (KindEntry::check, worlds/<kind>_kind.cpp) and the
// learner's validator as a backstop.
#include <cstdint>
#include <string>

#include "learning/tabular_features.h"
#include "learning/trainer.h"
#include "worlds/check_helpers.h"
#include "worlds/kind_table.h"
#include "worlds/learner_config.h"
#include "worlds/section_readers.h"

namespace pitch::worlds {

const Value* at_path(const Value& tree, std::initializer_list<std::string_view> keys) {
  const Value* v = &tree;
  for (std::string_view k : keys) {
    if (!v->is_map()) return nullptr;
    v = v->find(k);
    if (!v) return nullptr;
  }
  return v;
}

Blame blame(const Value& tree,
            std::initializer_list<std::pair<const char*, std::initializer_list<std::string_view>>>
                candidates,
            const Blame& fallback) {
  for (const auto& [path, keys] : candidates)
    if (const Value* v = at_path(tree, keys)) return {v->mark, path};
  return fallback;
}

std::uint64_t areas_of(const agents::GridDef& g) {
  return static_cast<std::uint64_t>(g.cols) * static_cast<std::uint64_t>(g.rows) + 2;
}

std::string grid_text(const agents::GridDef& g) {
  return std::to_string(g.cols) + " x " + std::to_string(g.rows) + " grid";
}

namespace {

std::string mib(std::uint64_t bytes) {
  return std::to_string((bytes + (std::uint64_t{1} << 20) - 1) >> 20) + " MiB";
}

TableShape table_shape(const World& w) {
  const KindEntry& kind = kind_entry(w);
  return kind.table_shape ? kind.table_shape(w) : TableShape{};
}

/// Whether the world's learner is sarsa-lambda over the unit tiles of a tabular kind.
bool unit_tiles(const World& w) {
  return w.learning.algo == learning::Algorithm::SarsaLambda && kind_entry(w).unit_tiles;
}

/// A dense table is allocated whole at the start of training: it must fit max_table_mb (the
/// unit-tile actor of sarsa-lambda: its weights, traces and float Q table together).
void check_table_size(const World& w, const Value& tree) {
  const TableShape t = table_shape(w);
  const bool linear = unit_tiles(w);
  if (t.states == 0 || (w.learning.table != learning::TableKind::Dense && !linear)) return;
  // states <= 2^41 and actions <= 5: no overflow.
  const std::uint64_t bytes = linear ? learning::unit_tile_bytes(t.states, t.actions)
                                     : t.states * t.actions * sizeof(float);
  const std::uint64_t limit = static_cast<std::uint64_t>(w.learning.max_table_mb) << 20;
  if (bytes <= limit) return;
  const Value* experiment = at_path(tree, {"experiment"});
  const Blame where = blame(tree,
                            {{"experiment.grid", {"experiment", "grid"}},
                             {"experiment.rows", {"experiment", "rows"}},
                             {"learning.max_table_mb", {"learning", "max_table_mb"}}},
                            {experiment ? experiment->mark : tree.mark, "experiment"});
  throw ConfigError(
      where.mark, where.path,
      "a " + t.grid + " has " + std::to_string(t.states) + " states x " +
          std::to_string(t.actions) + " actions: its " +
          (linear ? "sarsa-lambda weights and traces (doubles) and Q table (floats) need "
                  : "dense Q table needs ") +
          std::to_string(bytes) + " bytes (" + mib(bytes) + "), over learning.max_table_mb = " +
          std::to_string(w.learning.max_table_mb) + " MiB (use a smaller grid, a larger " +
          (linear ? "max_table_mb or a tabular algorithm with table: sparse)"
                  : "max_table_mb or table: sparse)"));
}

/// What the unit-tile actor cannot do, refused at the key: alpha 1/n (it keeps no visit
/// counts) and a tile index over 32 bits.
void check_unit_tiles(const World& w, const Value& tree) {
  if (!unit_tiles(w)) return;
  if (const std::string why = learning::visits_refusal(w.learning.algo, w.learning.alpha.decay);
      !why.empty()) {
    const Blame b =
        blame(tree, {{"learning.alpha", {"learning", "alpha"}}}, {tree.mark, "learning.alpha"});
    throw ConfigError(b.mark, b.path, why);
  }
  const TableShape t = table_shape(w);
  if (t.states * t.actions > 0xFFFFFFFFULL) {
    const Blame b = blame(
        tree,
        {{"experiment.grid", {"experiment", "grid"}}, {"experiment.rows", {"experiment", "rows"}}},
        {tree.mark, "experiment"});
    throw ConfigError(b.mark, b.path,
                      "a " + t.grid + " has " + std::to_string(t.states) + " states x " +
                          std::to_string(t.actions) +
                          " actions: over the 32-bit tile index of sarsa-lambda's unit tiles");
  }
}

/// A kind whose learners are tabular learns sarsa-lambda only over unit tiles, or over its own
/// continuous features where it has them (KindEntry::linear_features: team play).
void check_sarsa_lambda(const World& w, const Value& tree) {
  if (!kind_entry(w).tables) return;
  const bool lambda = w.learning.algo == learning::Algorithm::SarsaLambda;
  const bool opponent = w.confrontation.opponent_learns &&
                        w.confrontation.opponent_algo == learning::Algorithm::SarsaLambda &&
                        !lambda;
  if ((lambda && !unit_tiles(w) && !kind_entry(w).linear_features) || opponent) {
    const Blame b =
        opponent
            ? blame(tree, {{"experiment.opponent.algo", {"experiment", "opponent", "algo"}}},
                    {tree.mark, "experiment.opponent.algo"})
            : blame(tree, {{"learning.algo", {"learning", "algo"}}}, {tree.mark, "learning.algo"});
    throw ConfigError(b.mark, b.path,
                      opponent ? "head to head, sarsa-lambda (linear learners over team "
                                 "features) needs learning.algo sarsa-lambda too"
                               : "sarsa-lambda learns over tile-coded state variables: kinds "
                                 "'keepaway' and 'confrontation' (real variables) and kinds "
                                 "'gridworld' and 'ball_finding' (the state index over unit "
                                 "tiles) have them; kind '" +
                                     std::string(kind_name(w.kind)) + "' learns tables");
  }
}

}  // namespace

void check_experiment(const World& w, const Value& tree) {
  check_table_size(w, tree);
  check_unit_tiles(w, tree);
  if (const auto check = kind_entry(w).check) check(w, tree);
  check_sarsa_lambda(w, tree);
  backstop(tree, "learning", [&] { learning::validate(to_learner_config(w.learning)); });
}

}  // namespace pitch::worlds
