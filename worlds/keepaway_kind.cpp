// Kind keepaway in worlds/: its reader's entry, its checks (N v N-1, the region inside the field,
// the linear learner), the keys it refuses, its summary. No table: tile-coded weights.
#include <cmath>
#include <string>

#include "agents/keepaway.h"
#include "learning/schedule.h"
#include "sim/field.h"
#include "worlds/check_helpers.h"
#include "worlds/kind_parts.h"
#include "worlds/section_readers.h"

namespace pitch::worlds {

void read_keepaway_kind(MapReader& experiment, World& w) {
  read_keepaway(experiment, w.sim, w.keepaway);
}

/// Keepaway: the region inside the field, and the linear learner (the only one with features).
void check_keepaway_kind(const World& w, const Value& tree) {
  const agents::KeepawayDef& d = w.keepaway;
  const Value* experiment = at_path(tree, {"experiment"});
  const Mark here = experiment ? experiment->mark : tree.mark;
  if (d.keepers < 2 || d.takers != d.keepers - 1) {
    const Blame b =
        blame(tree, {{"teams.away", {"teams", "away"}}, {"teams", {"teams"}}}, {here, "teams"});
    throw ConfigError(b.mark, b.path,
                      "keepaway is N v N-1 with N >= 2 (home robots keep, away robots take): " +
                          std::to_string(d.keepers) + " home and " + std::to_string(d.takers) +
                          " away robots");
  }
  // Kickers are the experiment's: keepers kick passes at pass_speed, takers never kick.
  if (const Value* v = at_path(tree, {"robot", "kicker"}))
    throw ConfigError(v->mark, "robot.kicker",
                      "not used by kind 'keepaway' (the keepers' kickers give passes "
                      "experiment.pass_speed; takers do not kick)");
  const char* team_names[2] = {"home", "away"};
  for (int t = 0; t < 2; ++t) {
    const Value* robots = at_path(tree, {"teams", team_names[t], "robots"});
    if (robots == nullptr || !robots->is_seq()) continue;
    for (std::size_t i = 0; i < robots->seq.size(); ++i) {
      const Value& r = robots->seq[i];
      const std::string path =
          std::string("teams.") + team_names[t] + ".robots." + std::to_string(i);
      if (r.is_map() && r.index_of("kicker") >= 0)
        throw ConfigError(r.map[static_cast<std::size_t>(r.index_of("kicker"))].second.mark,
                          path + ".kicker",
                          "not used by kind 'keepaway' (the keepers' kickers give passes "
                          "experiment.pass_speed; takers do not kick)");
      const sim::RobotDef& def = w.sim.teams[static_cast<std::size_t>(t)].robots[i];
      const sim::Vec2 p = def.start.position() - d.centre;
      if (std::abs(p.x) > d.region / 2 || std::abs(p.y) > d.region / 2)
        throw ConfigError(r.mark, path + ".start",
                          "keepaway robots start inside the region (centre [" +
                              std::to_string(d.centre.x) + ", " + std::to_string(d.centre.y) +
                              "], side " + std::to_string(d.region) + " m)");
    }
  }
  const double h = d.region / 2;
  if (!sim::inside_field(w.sim.field, {d.centre.x - h, d.centre.y - h}) ||
      !sim::inside_field(w.sim.field, {d.centre.x + h, d.centre.y + h})) {
    const Blame b = blame(tree,
                          {{"experiment.region", {"experiment", "region"}},
                           {"experiment.centre", {"experiment", "centre"}}},
                          {here, "experiment.region"});
    throw ConfigError(b.mark, b.path,
                      "the " + std::to_string(d.region) + " m region does not fit the " +
                          std::to_string(w.sim.field.length) + " x " +
                          std::to_string(w.sim.field.width) + " m field");
  }
  if (!(d.start_jitter < d.region / 4)) {
    // Blamed on the key that gave it, in whichever file or --set it came from.
    const Blame b = blame(tree,
                          {{"experiment.start_jitter", {"experiment", "start_jitter"}},
                           {"experiment.region", {"experiment", "region"}}},
                          {here, "experiment.start_jitter"});
    throw ConfigError(b.mark, b.path,
                      "start_jitter " + std::to_string(d.start_jitter) +
                          " m is not below a quarter of the " + std::to_string(d.region) +
                          " m region (robots would start outside it)");
  }
  backstop(tree, "experiment", [&] { agents::validate(d); });
  if (w.learning.algo != learning::Algorithm::SarsaLambda) {
    const Blame b =
        blame(tree, {{"learning.algo", {"learning", "algo"}}}, {tree.mark, "learning.algo"});
    throw ConfigError(b.mark, b.path,
                      "not used by kind 'keepaway' (its state is real-valued: it learns with "
                      "sarsa-lambda over tile coding, not with the table of " +
                          std::string(learning::to_string(w.learning.algo)) + ")");
  }
  if (const std::string why = learning::visits_refusal(w.learning.algo, w.learning.alpha.decay);
      !why.empty()) {
    const Blame b =
        blame(tree, {{"learning.alpha", {"learning", "alpha"}}}, {tree.mark, "learning.alpha"});
    throw ConfigError(b.mark, b.path, "keepaway's " + why);
  }
}

/// The learner is sarsa-lambda here (check_keepaway_kind refuses any other at load).
std::string keepaway_unused_key(const World& w, std::string_view path) {
  if (path == "robot.dribbler" && w.keepaway.pass != agents::KeepawayPassStyle::kDribbler)
    return "not used by experiment.pass 'walk-round' (only the dribbler pass spins the keepers' "
           "dribblers)";
  if (path == "robot.dribbler.enabled" && w.keepaway.pass == agents::KeepawayPassStyle::kDribbler)
    return "not used by experiment.pass 'dribbler' (it turns the keepers' dribblers on and the "
           "takers' off)";
  if (path == "ball.position")
    return not_used_by_kind(w, "every episode puts the ball at the front of keeper 0");
  if (path == "referee.reset_on_goal")
    return not_used_by_kind(w, "a goal never resets the field there");
  if (path == "noise.kickoff_jitter")
    return not_used_by_kind(w, "every episode places the robots itself: experiment.start_jitter");
  if (path == "learning.table" || path == "learning.max_table_mb")
    return "not used by " + algo_text(w) +
           " (it learns tile weights, sized by experiment.tiles.table_size)";
  return "";
}

void describe_keepaway(const World& w, std::ostream& o) {
  const auto& k = w.keepaway;
  o << "keepaway   " << k.keepers << " v " << k.takers << " in a " << fixed_digits(k.region, 2)
    << " m square at [" << fixed_digits(k.centre.x, 2) << ", " << fixed_digits(k.centre.y, 2)
    << "], passes " << k.pass_speed << " m/s, takers " << k.taker_speed << " m/s\n";
  o << "tiles      " << k.tiles.tilings << " tilings per variable, widths " << k.tiles.distance
    << " m and " << fixed_digits(k.tiles.angle * 180 / 3.14159265358979, 1) << " deg, "
    << k.tiles.table_size << " weights\n";
}

}  // namespace pitch::worlds
