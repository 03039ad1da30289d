// pitch::agents macro-actions: one grid action executed by physics. The drive controller takes
// the robot to the centre of the neighbouring area; the decision epoch ends when the robot's
// centre is within tolerance of that centre, at the timeout, on a fault, or when a hook asks
// (the ball was found). Stay, and a move into a wall, brake in place for a short epoch.
#pragma once

#include <functional>

#include "agents/area_grid.h"
#include "agents/ball_finding_def.h"
#include "agents/drive_controller.h"
#include "agents/grid_action.h"
#include "sim/match.h"

namespace pitch::agents {

/// What one decision epoch did.
struct EpochOutcome {
  int start_area = 0;     ///< the robot's area when the epoch began
  int target_area = 0;    ///< the area the action leads to (== start_area for stay / a wall)
  bool moving = false;    ///< a move to another area (not stay, not into a wall)
  bool reached = false;   ///< moving, and the epoch ended with the robot at the target (within
                          ///< tolerance, or stopped by the hook inside the target area)
  bool stopped = false;   ///< the hook ended the epoch
  int physics_steps = 0;  ///< steps the epoch took
  sim::Fault fault = sim::Fault::kNone;  ///< the simulator's fault, if one ended the epoch
};

/// Called after every physics step of an epoch; returning true ends the epoch.
using StepHook = std::function<bool(const sim::MatchState&)>;

/// The drive-controller tuning used for grid moves: fast, accurate short point-to-point moves.
DriveParams grid_drive_params();

/// True if p is within the epoch tolerance of target: |dx| <= tolerance * cell_length and
/// |dy| <= tolerance * cell_width (the tolerance is a share of the cell size per axis).
bool within_tolerance(const AreaGrid& grid, const EpochDef& epoch, sim::Vec2 p, sim::Vec2 target);

/// Number of physics steps of a timeout (ceil(timeout / dt), at least 1).
int timeout_steps(const EpochDef& epoch, double dt);
/// Number of physics steps of a stay epoch (round(stay / dt), at least 1).
int stay_steps(const EpochDef& epoch, double dt);

/// Runs one decision epoch of `action` for robot `robot` of `match` (the other robots get zero
/// wheel speeds). Returns at once, with no step, if the match has already faulted.
EpochOutcome run_macro_action(sim::Match& match, int robot, const AreaGrid& grid,
                              const EpochDef& epoch, GridAction action,
                              const DriveParams& drive = grid_drive_params(),
                              const StepHook& after_step = {});

}  // namespace pitch::agents
