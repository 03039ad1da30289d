#include "tools/check/path_overlay.h"

#include <algorithm>
#include <stdexcept>

#include "render/render.h"
#include "tools/report/png_file.h"
#include "tools/report/report_kinds.h"

namespace pitch::check {

using report::GridPaths;
using report::render_png;
using report::report_kind;

std::pair<int, int> area_grid_of(const worlds::World& w) {
  const GridPaths* paths = report_kind(w).paths;
  return paths ? paths->grid(w) : std::pair<int, int>{0, 0};
}

std::vector<sim::Vec2> area_centres(const worlds::World& w,
                                    const std::vector<std::int64_t>& areas) {
  const auto [cols, rows] = area_grid_of(w);
  return area_centres(w, areas, cols, rows);
}

std::vector<sim::Vec2> area_centres(const worlds::World& w, const std::vector<std::int64_t>& areas,
                                    int cols, int rows) {
  const GridPaths* paths = report_kind(w).paths;
  if (cols < 1 || rows < 1 || !paths) return {};
  return paths->centres(w, areas, cols, rows);
}

void write_path_overlay(const worlds::World& w, const OverlayPath& first, const OverlayPath& second,
                        const std::string& title, const std::filesystem::path& file) {
  const GridPaths* paths = report_kind(w).paths;
  render::Scene scene;
  if (paths) {
    scene = paths->background(w, 800);
  } else {
    render::FieldStyle style;
    style.width_px = 800;
    style.height_px = 560;
    scene = render::field_scene(w.sim, style);
  }
  render::TrajectoryStyle a;
  a.color = render::rgb(0x56B4E9);
  a.width_px = 4.0;
  render::TrajectoryStyle b;
  b.color = render::rgb(0xE69F00);
  b.width_px = 2.0;
  render::add_trajectory(scene, first.points, a);
  render::add_trajectory(scene, second.points, b);
  if (paths && paths->foreground) paths->foreground(w, scene);
  // The markers add_trajectory puts at both ends of each path, explained beside the paths.
  const render::Color grey = render::rgb(0x404040);
  const render::LegendEntry legend[] = {
      {a.color, first.label},
      {b.color, second.label},
      {grey, "ring: where a path starts", render::Swatch::kMarker, render::MarkerShape::kRing},
      {grey, "square: where it ends", render::Swatch::kMarker, render::MarkerShape::kSquare}};
  render::add_legend(scene, legend, render::Corner::kBottomRight);
  render::add_title(scene, title);
  render::Renderer renderer;
  std::filesystem::create_directories(file.parent_path());
  render_png(renderer, scene, file);
}

}  // namespace pitch::check
