// Kind shoot in worlds/: its reader's entry, its table, its checks, the keys it refuses.
#include <string>

#include "agents/goalkeeper.h"
#include "agents/grid_action.h"
#include "agents/possession_state.h"
#include "agents/shoot_actions.h"
#include "worlds/check_helpers.h"
#include "worlds/kind_parts.h"
#include "worlds/section_readers.h"

namespace pitch::worlds {

void read_shoot_kind(MapReader& experiment, World& w) {
  read_shoot(experiment, w.sim, w.shoot);
}

TableShape shoot_table_shape(const World& w) {
  TableShape t;
  const std::uint64_t a = areas_of(w.shoot.grid);
  t.states =
      a * a + (w.shoot.buckets.angle_deg.size() + 1) * (w.shoot.buckets.distance_cm.size() + 1);
  t.actions = agents::kNumGridActions;
  t.grid = grid_text(w.shoot.grid);
  return t;
}

void check_shoot_kind(const World& w, const Value& tree) {
  backstop(tree, "experiment", [&] {
    agents::validate(w.shoot.buckets);
    agents::validate(w.shoot.keeper);
    agents::validate(w.shoot.actions);
  });
}

std::string shoot_unused_key(const World& w, std::string_view path) {
  if (path == "robot.dribbler")
    return not_used_by_kind(
        w, "only kind 'confrontation' and keepaway's experiment.pass 'dribbler' spin a dribbler");
  if (path == "ball.position")
    return not_used_by_kind(w,
                            "every episode places the ball within experiment.placement, and a "
                            "goal does not reset it");
  if (path == "referee.reset_on_goal")
    return not_used_by_kind(w, "a goal never resets the field there");
  return "";
}

}  // namespace pitch::worlds
