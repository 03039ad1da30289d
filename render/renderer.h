// pitch::render renderer: the object callers keep (an OSMesa context and the font) to turn
// scenes into images (encode_png makes PNG bytes of them; render writes no files).
#pragma once

#include <memory>

#include "render/gl_context.h"
#include "render/image.h"
#include "render/rasterize_gl.h"
#include "render/scene.h"
#include "render/text.h"

namespace pitch::render {

/// Renders scenes off-screen. Make one per thread and reuse it (context creation ~15 ms, a
/// frame ~1 ms); more than one may exist. The font is loaded at the first scene with text.
class Renderer {
 public:
  /// Creates the GL context; throws std::runtime_error if OSMesa is unusable.
  explicit Renderer(RenderOptions options = {});

  /// Renders a scene to a top-down RGBA image of the view's size.
  Image render(const Scene& scene);

  /// Renders a scene into `out`, reusing its storage (saves an allocation per frame in loops).
  void render(const Scene& scene, Image& out);

  /// The GL context, e.g. for its description.
  GlContext& context() { return context_; }

 private:
  RenderOptions options_;
  GlContext context_;
  std::unique_ptr<Font> font_;
};

}  // namespace pitch::render
