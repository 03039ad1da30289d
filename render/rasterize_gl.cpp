// pitch::render rasterization with the fixed-function pipeline: one client-side vertex array of
// coloured triangles drawn batch by batch, text as alpha textures modulated by the text colour.
// The projection maps pixel row 0 to the framebuffer's bottom row, which glReadPixels returns
// first, so the image needs no row flip.
#include "render/rasterize_gl.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <stdexcept>

#include "render/tessellate.h"

namespace pitch::render {
namespace {

// Fractions of the text box at which each anchor lies: {x, y}, y measured downward.
Vec2 anchor_fraction(Anchor anchor) {
  switch (anchor) {
    case Anchor::kTopLeft:
      return {0.0, 0.0};
    case Anchor::kTop:
      return {0.5, 0.0};
    case Anchor::kTopRight:
      return {1.0, 0.0};
    case Anchor::kLeft:
      return {0.0, 0.5};
    case Anchor::kCenter:
      return {0.5, 0.5};
    case Anchor::kRight:
      return {1.0, 0.5};
    case Anchor::kBottomLeft:
      return {0.0, 1.0};
    case Anchor::kBottom:
      return {0.5, 1.0};
    case Anchor::kBottomRight:
      return {1.0, 1.0};
  }
  return {0.0, 0.0};
}

void draw_text(Font& font, const Text& text, Vec2 anchor_px, GLuint texture) {
  if (text.text.empty() || text.color.a <= 0.0f) return;
  const TextBitmap bitmap = font.rasterize(text.text, text.size_px);
  const Vec2 f = anchor_fraction(text.anchor);
  // Bitmap top-left in the text's own frame (u along the text, v down the glyphs), on whole
  // pixels so glyphs stay crisp with nearest-texel sampling.
  const double u0 = std::round(-f.x * bitmap.box_width) - bitmap.pad;
  const double v0 = std::round(-f.y * bitmap.box_height) - bitmap.pad;
  const double ax = std::round(anchor_px.x), ay = std::round(anchor_px.y);
  auto to_pixel = [&](double u, double v) {
    return text.vertical ? Vec2{ax + v, ay - u} : Vec2{ax + u, ay + v};
  };
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, bitmap.width, bitmap.height, 0, GL_ALPHA,
               GL_UNSIGNED_BYTE, bitmap.alpha.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
  glColor4f(text.color.r, text.color.g, text.color.b, text.color.a);
  const double w = bitmap.width, h = bitmap.height;
  const Vec2 corners[4] = {to_pixel(u0, v0), to_pixel(u0 + w, v0), to_pixel(u0 + w, v0 + h),
                           to_pixel(u0, v0 + h)};
  const float tex[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    glTexCoord2f(tex[i][0], tex[i][1]);
    glVertex2d(corners[i].x, corners[i].y);
  }
  glEnd();
  glDisable(GL_TEXTURE_2D);
}

bool has_text(const Scene& scene) {
  return count_of<Text>(scene.world) > 0 || count_of<Text>(scene.overlay) > 0;
}

}  // namespace

void rasterize(GlContext& context, Font* font, const Scene& scene, const RenderOptions& options,
               Image& out) {
  if (font == nullptr && has_text(scene)) {
    throw std::invalid_argument("rasterize: the scene has text but no font was given");
  }
  const View& view = scene.view;
  if (!(view.world_max.x > view.world_min.x) || !(view.world_max.y > view.world_min.y)) {
    throw std::invalid_argument("rasterize: the view's world rectangle is empty");
  }
  const DrawList list = tessellate(scene);
  context.begin_frame(view.width_px, view.height_px, options.samples);

  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_TEXTURE_2D);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, scene.background.a);
  glClear(GL_COLOR_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, view.width_px, 0.0, view.height_px, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  GLuint texture = 0;
  if (has_text(scene)) glGenTextures(1, &texture);
  if (!list.vertices.empty()) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &list.vertices[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), &list.vertices[0].r);
  }
  for (const DrawBatch& batch : list.batches) {
    if (batch.text != nullptr) {
      glEnable(GL_BLEND);
      draw_text(*font, *batch.text, batch.text_anchor_px, texture);
    } else if (batch.vertex_count > 0) {
      if (batch.blend) {
        glEnable(GL_BLEND);
      } else {
        glDisable(GL_BLEND);  // opaque cores: llvmpipe skips reading the destination
      }
      glShadeModel(batch.smooth ? GL_SMOOTH : GL_FLAT);  // flat: one colour per triangle
      glDrawArrays(GL_TRIANGLES, batch.first_vertex, batch.vertex_count);
    }
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  if (texture != 0) glDeleteTextures(1, &texture);
  context.end_frame(out);
}

}  // namespace pitch::render
