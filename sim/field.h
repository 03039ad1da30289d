// pitch::sim field geometry: pure functions of a FieldDef (no Box2D), shared by the physics,
// the referee and anyone drawing or discretising the field.
#pragma once

#include <vector>

#include "sim/types.h"
#include "sim/world_def.h"

namespace pitch::sim {

/// The wall outline: field rectangle with a goal pocket in each short wall, wound clockwise
/// (the side Box2D's one-sided chain collides with is then the inside). Not closed: the last
/// vertex connects back to the first.
std::vector<Vec2> wall_outline(const FieldDef& field);

/// How far past the walls a robot's centre may be before it counts as escaped (Fault::
/// kRobotEscaped): a robot pushed hard into a corner sinks a little into the wall. Metres.
inline constexpr double kRobotEscapeMargin = 0.05;

/// True if p lies in the field rectangle or a goal pocket grown by margin (metres).
bool inside_field(const FieldDef& field, Vec2 p, double margin = 0.0);

/// The team credited with a goal if a ball of this radius at p is wholly inside a pocket, else -1.
/// Team 0 (home) attacks +x, so the +x pocket counts for team 0.
int goal_scored_by(const FieldDef& field, Vec2 ball, double radius);

/// The centre of the goal mouth team `team` attacks (on the goal line).
Vec2 attacked_goal(const FieldDef& field, int team);

}  // namespace pitch::sim
