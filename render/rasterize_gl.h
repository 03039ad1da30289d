// pitch::render rasterization: Scene -> pixels with legacy OpenGL on an OSMesa context.
#pragma once

#include "render/gl_context.h"
#include "render/image.h"
#include "render/scene.h"
#include "render/text.h"

namespace pitch::render {

/// Rendering settings.
struct RenderOptions {
  /// MSAA samples (0 or 1: none; clamped to the driver's maximum). Shapes are anti-aliased by
  /// their geometry already; 4 samples also smooth rectangle and band edges, at about 4x the
  /// fill cost on llvmpipe.
  int samples = 0;
};

/// Draws a scene with the context into `out`, a top-down RGBA image of the view's size (its
/// storage is reused). `font` may be null when the scene holds no Text (std::invalid_argument
/// otherwise).
void rasterize(GlContext& context, Font* font, const Scene& scene, const RenderOptions& options,
               Image& out);

}  // namespace pitch::render
