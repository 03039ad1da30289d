// pitch::render tessellation: a Scene becomes coloured triangles in pixel coordinates plus text
// draws, in drawing order. Pure (no GL), so geometry can be tested without a context.
// Edges of lines, discs, rings, boxes and markers get a 1-pixel alpha fringe (anti-aliasing
// without multisampling); axis-aligned rectangles and free triangles keep hard edges so that
// adjacent cells and bands show no seams.
#pragma once

#include <cstdint>
#include <vector>

#include "render/scene.h"

namespace pitch::render {

/// A triangle vertex in pixels (origin top-left, y down) with an 8-bit RGBA colour.
struct Vertex {
  float x = 0.0f;
  float y = 0.0f;
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

/// One step of drawing: a run of triangles, or one text label.
struct DrawBatch {
  int first_vertex = 0;
  int vertex_count = 0;        ///< triangles: vertex_count / 3 of them
  bool blend = false;          ///< some vertex is translucent: draw with blending
  bool smooth = false;         ///< colours vary across triangles (fringes): smooth shading
  const Text* text = nullptr;  ///< set for a text draw (points into the scene)
  Vec2 text_anchor_px;         ///< the text's anchor point in pixels
};

/// Everything a rasterizer needs, in order.
struct DrawList {
  std::vector<Vertex> vertices;
  std::vector<DrawBatch> batches;
};

/// Tessellates the world layer (through the view) and then the overlay layer. The list refers
/// to the scene's Text items, so the scene must outlive it.
DrawList tessellate(const Scene& scene);

}  // namespace pitch::render
