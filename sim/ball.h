// pitch::sim internal: rolling resistance of the ball.
#pragma once

#include <box2d/box2d.h>

#include "sim/world_def.h"

namespace pitch::sim::detail {

/// Slows a rolling ball by rolling_deceleration * dt (never past rest). The velocity-proportional
/// part, linear_damping, is left to Box2D's body damping.
void apply_rolling_resistance(b2Body& ball, const BallDef& def, double dt);

}  // namespace pitch::sim::detail
