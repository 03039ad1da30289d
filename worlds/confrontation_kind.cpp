// Kind confrontation in worlds/: its reader's entry, its table, its checks, the keys it refuses.
#include <string>

#include "agents/confrontation.h"
#include "agents/grid_action.h"
#include "learning/schedule.h"
#include "worlds/check_helpers.h"
#include "worlds/kind_parts.h"
#include "worlds/section_readers.h"

namespace pitch::worlds {

void read_confrontation_kind(MapReader& experiment, World& w) {
  read_confrontation(experiment, w.confrontation);
}

TableShape confrontation_table_shape(const World& w) {
  TableShape t;
  const std::uint64_t a = areas_of(w.confrontation.grid);
  t.states = a * a * 4 *
             static_cast<std::uint64_t>(
                 agents::confrontation_roles(w.confrontation.team_size));  // as the env's
  t.actions = agents::kNumGridActions;
  t.grid = grid_text(w.confrontation.grid);
  return t;
}

/// Every algorithm trains team play (one loop): only the environment's own validator.
void check_confrontation_kind(const World& w, const Value& tree) {
  backstop(tree, "experiment", [&] { agents::validate(w.confrontation); });
  // The linear team learners (agents/team_features.h) keep no visit counts.
  if (w.learning.algo != learning::Algorithm::SarsaLambda) return;
  if (const std::string why = learning::visits_refusal(w.learning.algo, w.learning.alpha.decay);
      !why.empty()) {
    const Blame b =
        blame(tree, {{"learning.alpha", {"learning", "alpha"}}}, {tree.mark, "learning.alpha"});
    throw ConfigError(b.mark, b.path, why);
  }
}

std::string confrontation_unused_key(const World& w, std::string_view path) {
  const bool linear = w.learning.algo == learning::Algorithm::SarsaLambda;
  if (path == "experiment.tiles" && !linear)
    return "not used by " + algo_text(w) + " (only sarsa-lambda learns tile weights)";
  if (path == "experiment.learners" && !linear)
    return "not used by " + algo_text(w) +
           " (per-robot or shared weights: sarsa-lambda only; optimized-sarsa shares its table "
           "by beta)";
  if (path == "learning.entities")
    return not_used_by_kind(w,
                            "every learning robot is an actor of one match; there are no copies");
  if (path == "referee.reset_on_goal")
    return not_used_by_kind(w, "a goal always resets the field there");
  return "";
}

}  // namespace pitch::worlds
