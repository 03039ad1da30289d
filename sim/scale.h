// pitch::sim internal: the one place that fixes how SI units map onto Box2D units.
// Box2D 2.4 compiles in a 5 mm contact slop and a 1 cm polygon skin; at 1 unit = 0.1 m they
// shrink to 0.5 mm and 1 mm, small next to a 21 mm ball. Mass stays in kilograms and time in
// seconds, so forces scale like lengths (1 N = kUnitsPerMetre Box2D force units).
// Note: Box2D caps a body's travel at b2_maxTranslation (2 units) per step, i.e. 12 m/s at 60 Hz.
#pragma once

#include <box2d/box2d.h>

#include "sim/types.h"

namespace pitch::sim::detail {

/// Box2D length units per metre.
inline constexpr double kUnitsPerMetre = 10.0;

/// Metres to Box2D units.
inline float to_units(double metres) {
  return static_cast<float>(metres * kUnitsPerMetre);
}
/// A point or velocity in SI to Box2D units.
inline b2Vec2 to_units(Vec2 v) {
  return {to_units(v.x), to_units(v.y)};
}
/// Box2D units to metres.
inline double to_metres(float units) {
  return static_cast<double>(units) / kUnitsPerMetre;
}
/// A Box2D point or velocity to SI.
inline Vec2 to_metres(b2Vec2 v) {
  return {to_metres(v.x), to_metres(v.y)};
}

}  // namespace pitch::sim::detail
