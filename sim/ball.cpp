#include "sim/ball.h"

#include "sim/scale.h"

namespace pitch::sim::detail {

void apply_rolling_resistance(b2Body& ball, const BallDef& def, double dt) {
  const b2Vec2 v = ball.GetLinearVelocity();
  const double speed = v.Length();
  if (speed == 0.0) return;
  const double slowed = speed - def.rolling_deceleration * kUnitsPerMetre * dt;
  // Setting the velocity (instead of a force) stops the ball exactly instead of reversing it.
  ball.SetLinearVelocity(slowed > 0.0 ? static_cast<float>(slowed / speed) * v : b2Vec2(0, 0));
}

}  // namespace pitch::sim::detail
