// pitch::render scene: plain primitives in world (metres) or pixel coordinates, and the camera.
// A Scene is built by pure functions (scene_builders.h, plot.h) and drawn by a Renderer.
//
// Units: positions, sizes and radii are in the layer's coordinates (metres for the world layer,
// pixels for the overlay layer); line widths, marker sizes and text sizes are always pixels.
// Pixel coordinates have their origin at the image's top-left corner, y pointing down.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "sim/types.h"

namespace pitch::render {

using sim::Pose;
using sim::Vec2;

/// A straight (non-premultiplied) RGBA colour, each channel in [0, 1].
struct Color {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;

  friend bool operator==(const Color&, const Color&) = default;
};

/// A colour from 0xRRGGBB and an alpha in [0, 1].
constexpr Color rgb(std::uint32_t hex, float alpha = 1.0f) {
  return {static_cast<float>((hex >> 16) & 0xff) / 255.0f,
          static_cast<float>((hex >> 8) & 0xff) / 255.0f, static_cast<float>(hex & 0xff) / 255.0f,
          alpha};
}

/// The same colour with another alpha.
constexpr Color with_alpha(Color c, float alpha) {
  return {c.r, c.g, c.b, alpha};
}

/// An axis-aligned filled rectangle, optionally outlined.
struct FilledRect {
  Vec2 min;
  Vec2 max;
  Color fill;
  Color outline{0, 0, 0, 0};
  double outline_px = 0.0;  ///< 0: no outline
};

/// A filled disc (ellipse if the view is anisotropic), optionally outlined.
struct Disc {
  Vec2 centre;
  double radius = 0.0;
  Color fill;
  Color outline{0, 0, 0, 0};
  double outline_px = 0.0;  ///< 0: no outline
};

/// An oriented box (a robot): centred on pose, `length` along the heading, `width` across it;
/// optionally a heading line from the centre to the middle of the front face.
struct OrientedBox {
  Pose pose;
  double length = 0.0;
  double width = 0.0;
  Color fill;
  Color outline{0, 0, 0, 0};
  double outline_px = 0.0;  ///< 0: no outline
  Color heading{0, 0, 0, 0};
  double heading_px = 0.0;  ///< 0: no heading line
};

/// An open or closed polyline with round joins and caps.
struct Polyline {
  std::vector<Vec2> points;
  Color color;
  double width_px = 1.0;
  bool closed = false;
};

/// A straight arrow from `from` to `to`; the head takes `head_fraction` of its length.
struct Arrow {
  Vec2 from;
  Vec2 to;
  Color color;
  double width_px = 1.5;
  double head_fraction = 0.4;
};

/// Filled triangles: every three vertices make one (bands, custom shapes).
struct Triangles {
  std::vector<Vec2> vertices;
  Color color;
};

/// Shapes of markers drawn at a point with a size in pixels.
enum class MarkerShape { kDisc, kRing, kSquare, kCross, kStar, kDiamond };

/// A marker at a point: size_px is its diameter; ring and cross strokes are line_px wide.
struct Marker {
  Vec2 at;
  MarkerShape shape = MarkerShape::kDisc;
  Color color;
  double size_px = 8.0;
  double line_px = 2.0;
  Color outline{0, 0, 0, 0};  ///< drawn around filled shapes when alpha > 0
};

/// Where a text's anchor point lies on the text's box.
enum class Anchor {
  kTopLeft,
  kTop,
  kTopRight,
  kLeft,
  kCenter,
  kRight,
  kBottomLeft,
  kBottom,
  kBottomRight
};

/// A one-line UTF-8 text label in DejaVu Sans. The box spans the font's ascender to descender.
struct Text {
  Vec2 at;
  std::string text;
  double size_px = 12.0;
  Color color;
  Anchor anchor = Anchor::kTopLeft;
  bool vertical = false;  ///< rotated 90 degrees counter-clockwise (reads bottom to top)
};

/// One drawable item.
using Primitive =
    std::variant<FilledRect, Disc, OrientedBox, Polyline, Arrow, Triangles, Marker, Text>;

/// An ordered list of primitives; later items are drawn over earlier ones.
struct Layer {
  std::vector<Primitive> items;

  /// Appends one primitive.
  template <typename T>
  void add(T primitive) {
    items.emplace_back(std::move(primitive));
  }
};

/// The camera: the world rectangle shown and the image size. y up in the world, down in pixels.
struct View {
  Vec2 world_min{-1.0, -1.0};
  Vec2 world_max{1.0, 1.0};
  int width_px = 800;
  int height_px = 560;
};

/// A full image: the world layer (drawn through the view), then the pixel overlay on top.
struct Scene {
  View view;
  Color background = rgb(0xffffff);
  Layer world;
  Layer overlay;
};

/// Maps a world point to pixel coordinates (origin top-left, y down).
Vec2 world_to_pixel(const View& view, Vec2 world);

/// Maps a pixel coordinate back to the world.
Vec2 pixel_to_world(const View& view, Vec2 pixel);

/// Pixels per metre along x and y.
Vec2 pixels_per_unit(const View& view);

/// A view of `width_px` x `height_px` that shows the world rectangle [lo, hi] with `margin_px`
/// pixels around it at one scale for x and y, centred (the other axis gets extra room).
View fit_view(Vec2 lo, Vec2 hi, int width_px, int height_px, double margin_px = 0.0);

/// The number of primitives of type T in a layer.
template <typename T>
int count_of(const Layer& layer) {
  int n = 0;
  for (const Primitive& p : layer.items) n += std::holds_alternative<T>(p) ? 1 : 0;
  return n;
}

}  // namespace pitch::render
