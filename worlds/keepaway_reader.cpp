// Reads `experiment` of kind keepaway (Stone, Sutton and Kuhlmann 2005: N keepers against N-1
// takers in a square region). Cross-section checks (the region inside the field, takers =
// keepers - 1, the learner) are in experiment_checks.cpp.
#include <cmath>
#include <numbers>

#include "worlds/section_readers.h"

namespace pitch::worlds {

void read_keepaway(MapReader& e, const sim::WorldDef& sim, agents::KeepawayDef& d) {
  // The teams are the players: home robots keep, away robots take.
  d.keepers = static_cast<int>(sim.teams[0].robots.size());
  d.takers = static_cast<int>(sim.teams[1].robots.size());
  d.region = e.number("region", d.region, {0.0, 100.0, true, false});
  if (e.has("centre")) {
    const auto c = e.numbers("centre", {d.centre.x, d.centre.y}, 2);
    d.centre = {c[0], c[1]};
  }
  d.pass_speed = e.number("pass_speed", d.pass_speed, {0.0, 10.0, true, false});
  d.strike_speed = e.number("strike_speed", d.strike_speed, {0.0, 10.0, true, false});
  d.hold_time = e.number("hold_time", d.hold_time, {0.0, 10.0, true, false});
  d.keeper_speed = e.number("keeper_speed", d.keeper_speed, {0.0, 10.0, true, false});
  d.taker_speed = e.number("taker_speed", d.taker_speed, {0.0, 10.0, true, false});
  d.control_gap = e.number("control_gap", d.control_gap, {0.0, 1.0, true, false});
  d.control_speed = e.number("control_speed", d.control_speed, {0.0, 10.0, true, false});
  d.taker_gap = e.number("taker_gap", d.taker_gap, {0.0, 1.0, true, false});
  d.max_time = e.number("max_time", d.max_time, {0.0, 3600.0, true, false});
  d.hand_hold_distance =
      e.number("hand_hold_distance", d.hand_hold_distance, {0.0, 100.0, true, false});
  d.start_jitter = e.number("start_jitter", d.start_jitter, {0.0, 1.0, false, false});
  d.eval_episodes = static_cast<int>(e.integer("eval_episodes", d.eval_episodes, 1, 100'000));
  const std::string start =
      e.choice("start_placement", d.start == agents::KeepawayStart::kRandom ? "random" : "corners",
               {"corners", "random"});
  d.start = start == "random" ? agents::KeepawayStart::kRandom : agents::KeepawayStart::kCorners;
  d.actuator_noise = e.number("actuator_noise", d.actuator_noise, {0.0, 0.5, false, false});
  d.kick_noise = e.number("kick_noise", d.kick_noise, {0.0, 0.5, false, false});
  d.per_keeper = e.choice("learners", d.per_keeper ? "per-keeper" : "shared",
                          {"per-keeper", "shared"}) == "per-keeper";
  d.clear_unchosen_traces = e.boolean("clear_unchosen_traces", d.clear_unchosen_traces);
  const bool dribbler = d.pass == agents::KeepawayPassStyle::kDribbler;
  d.pass = e.choice("pass", dribbler ? "dribbler" : "walk-round", {"walk-round", "dribbler"}) ==
                   "dribbler"
               ? agents::KeepawayPassStyle::kDribbler
               : agents::KeepawayPassStyle::kWalkRound;
  d.pass_arrival_speed =
      e.number("pass_arrival_speed", d.pass_arrival_speed, {0.0, 10.0, true, false});
  MapReader tiles = e.child("tiles");
  d.tiles.tilings = static_cast<int>(tiles.integer("tilings", d.tiles.tilings, 1, 256));
  // Tile widths from 1 mm and 0.1 degree: a narrower tile is no finer learning, only tile
  // coordinates past any integer (1e-300 would collapse every tile).
  d.tiles.distance = tiles.number("distance", d.tiles.distance, {0.001, 100.0, false, false});
  const double deg =
      tiles.number("angle_deg", d.tiles.angle * 180 / std::numbers::pi, {0.1, 360.0, false, false});
  d.tiles.angle = deg * std::numbers::pi / 180;
  d.tiles.table_size = static_cast<unsigned>(
      tiles.integer("table_size", d.tiles.table_size, 1, std::int64_t{1} << 26));
  tiles.finish();
}

}  // namespace pitch::worlds
