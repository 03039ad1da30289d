// pitch::render renderer.
#include "render/renderer.h"

namespace pitch::render {

Renderer::Renderer(RenderOptions options) : options_(options) {}

Image Renderer::render(const Scene& scene) {
  Image image;
  render(scene, image);
  return image;
}

void Renderer::render(const Scene& scene, Image& out) {
  if (!font_ && (count_of<Text>(scene.world) > 0 || count_of<Text>(scene.overlay) > 0)) {
    font_ = std::make_unique<Font>();
  }
  rasterize(context_, font_.get(), scene, options_, out);
}

}  // namespace pitch::render
