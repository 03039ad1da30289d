#include "agents/macro_action.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

namespace pitch::agents {

DriveParams grid_drive_params() {
  // The epoch ends on entering the tolerance box, not at rest, so the final creep can be
  // steeper and the turns faster than drive_to's stop-at-the-point defaults: over random moves
  // this cuts the mean epoch from about 20 to under 15 physics steps on the 1602 grid while
  // still reaching the target in all but about 1 in 10,000 epochs.
  DriveParams p;
  p.turn_gain = 15.0;
  p.distance_gain = 12.0;
  return p;
}

bool within_tolerance(const AreaGrid& grid, const EpochDef& epoch, sim::Vec2 p, sim::Vec2 target) {
  return std::abs(p.x - target.x) <= epoch.tolerance * grid.cell_length &&
         std::abs(p.y - target.y) <= epoch.tolerance * grid.cell_width;
}

int timeout_steps(const EpochDef& epoch, double dt) {
  return std::max(1, static_cast<int>(std::ceil(epoch.timeout / dt - 1e-9)));
}

int stay_steps(const EpochDef& epoch, double dt) {
  return std::max(1, static_cast<int>(std::lround(epoch.stay / dt)));
}

EpochOutcome run_macro_action(sim::Match& match, int robot, const AreaGrid& grid,
                              const EpochDef& epoch, GridAction action, const DriveParams& drive,
                              const StepHook& after_step) {
  EpochOutcome out;
  const sim::MatchState* state = &match.state();
  out.fault = state->fault;
  if (out.fault != sim::Fault::kNone) return out;
  out.start_area = area_of(grid, state->robots[robot].pose.position());
  out.target_area = neighbour_area(grid, out.start_area, action);
  out.moving = out.target_area != out.start_area;

  std::array<sim::WheelCommand, sim::kMaxRobots> commands{};
  const std::span<const sim::WheelCommand> all(commands.data(),
                                               static_cast<std::size_t>(match.robot_count()));
  const double dt = match.def().physics.dt;
  const sim::RobotDef& robot_def = match.robot_def(robot);
  const sim::Vec2 target = area_centre(grid, out.target_area);
  const int limit = out.moving ? timeout_steps(epoch, dt) : stay_steps(epoch, dt);
  for (int k = 0; k < limit; ++k) {
    // Stay brakes: zero wheel speeds, which the wheels reach at max_wheel_accel.
    commands[robot] = out.moving ? drive_to(state->robots[robot].pose, target, robot_def, drive)
                                 : sim::WheelCommand{};
    state = &match.step(all);
    ++out.physics_steps;
    if (state->fault != sim::Fault::kNone) {
      out.fault = state->fault;
      break;
    }
    const sim::Vec2 p = state->robots[robot].pose.position();
    if (out.moving && within_tolerance(grid, epoch, p, target)) out.reached = true;
    if (after_step && after_step(*state)) {
      out.stopped = true;
      if (out.moving && area_of(grid, p) == out.target_area) out.reached = true;
      break;
    }
    if (out.reached) break;
  }
  return out;
}

}  // namespace pitch::agents
