// pitch::sim basic value types: 2D vectors and poses in SI units (metres, radians).
#pragma once

#include <cmath>

namespace pitch::sim {

/// A 2D vector in metres (or m/s); origin at the centre spot, x toward the away goal, y up.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2 a, Vec2 b) = default;
  /// Euclidean length.
  double norm() const { return std::hypot(x, y); }
  /// Dot product.
  double dot(Vec2 o) const { return x * o.x + y * o.y; }
};

/// A planar pose: position and heading (radians, counter-clockwise from +x).
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;

  /// The position part.
  Vec2 position() const { return {x, y}; }
  friend bool operator==(const Pose&, const Pose&) = default;
};

}  // namespace pitch::sim
