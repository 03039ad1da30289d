// pitch::render scene: the world <-> pixel mapping.
#include "render/scene.h"

#include <algorithm>
#include <cassert>

namespace pitch::render {

Vec2 pixels_per_unit(const View& view) {
  return {view.width_px / (view.world_max.x - view.world_min.x),
          view.height_px / (view.world_max.y - view.world_min.y)};
}

Vec2 world_to_pixel(const View& view, Vec2 world) {
  const Vec2 s = pixels_per_unit(view);
  return {(world.x - view.world_min.x) * s.x, (view.world_max.y - world.y) * s.y};
}

Vec2 pixel_to_world(const View& view, Vec2 pixel) {
  const Vec2 s = pixels_per_unit(view);
  return {view.world_min.x + pixel.x / s.x, view.world_max.y - pixel.y / s.y};
}

View fit_view(Vec2 lo, Vec2 hi, int width_px, int height_px, double margin_px) {
  assert(hi.x > lo.x && hi.y > lo.y && width_px > 0 && height_px > 0);
  const double usable_w = std::max(1.0, width_px - 2.0 * margin_px);
  const double usable_h = std::max(1.0, height_px - 2.0 * margin_px);
  const double scale = std::min(usable_w / (hi.x - lo.x), usable_h / (hi.y - lo.y));
  const Vec2 centre = 0.5 * (lo + hi);
  const Vec2 half{0.5 * width_px / scale, 0.5 * height_px / scale};
  View view;
  view.world_min = centre - half;
  view.world_max = centre + half;
  view.width_px = width_px;
  view.height_px = height_px;
  return view;
}

}  // namespace pitch::render
