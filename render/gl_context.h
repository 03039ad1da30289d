// pitch::render OpenGL context: an OSMesa (software, llvmpipe) context with an off-screen
// framebuffer of any size. No display and no GPU needed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace pitch::render {

/// An OSMesa compatibility-profile context that owns its off-screen framebuffers. Creation costs
/// about 15 ms, so make one and render many frames with it; several may exist in a process (each
/// frame makes its own context current). Use one from one thread at a time; not copyable.
class GlContext {
 public:
  /// Creates the context; throws std::runtime_error if OSMesa fails or GL does not respond
  /// (for example when libGL is linked as well, which turns every GL call into a no-op).
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current and binds a width x height target with `samples` MSAA samples
  /// (clamped to what the driver offers; 0 or 1 for none). Sets the viewport to the target.
  void begin_frame(int width, int height, int samples);

  /// Resolves multisampling and reads the frame back into `out` (resized; its storage is reused
  /// when the size is unchanged). Rows come back in framebuffer order (bottom-up); the
  /// renderer's projection puts pixel row 0 at the framebuffer's bottom so the result is
  /// top-down as an Image expects. Throws std::runtime_error on a GL error.
  void end_frame(Image& out);

  /// The most MSAA samples the driver supports (4 on llvmpipe).
  int max_samples() const { return max_samples_; }

  /// GL_RENDERER and GL_VERSION, for logs.
  const std::string& description() const { return description_; }

 private:
  void make_current();
  void release_targets();

  void* context_ = nullptr;  // OSMesaContext
  std::vector<std::uint8_t> dummy_buffer_;
  int max_samples_ = 0;
  std::string description_;
  // Off-screen targets, recreated when the size or sample count changes.
  unsigned msaa_fbo_ = 0;
  unsigned msaa_rb_ = 0;
  unsigned resolve_fbo_ = 0;
  unsigned resolve_rb_ = 0;
  int width_ = 0;
  int height_ = 0;
  int samples_ = -1;
};

}  // namespace pitch::render
