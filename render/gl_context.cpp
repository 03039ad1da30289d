// pitch::render OSMesa context. OSMesa's own colour buffer is a 1x1 placeholder: frames are drawn
// into framebuffer objects, so one context serves any image size without reallocating it.
#include "render/gl_context.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pitch::render {
namespace {

OSMesaContext as_osmesa(void* p) {
  return static_cast<OSMesaContext>(p);
}

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(s));
}

}  // namespace

GlContext::GlContext() : dummy_buffer_(4, 0) {
  // A legacy (compatibility) context: fixed-function pipeline, client-side vertex arrays.
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (ctx == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
  context_ = ctx;
  make_current();
  const std::string version = gl_string(GL_VERSION);
  if (version.empty()) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error(
        "OSMesa context does not answer glGetString (is libGL linked besides libOSMesa?)");
  }
  description_ = gl_string(GL_RENDERER) + ", OpenGL " + version;
  GLint samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &samples);
  max_samples_ = std::max(0, static_cast<int>(samples));
}

GlContext::~GlContext() {
  if (OSMesaMakeCurrent(as_osmesa(context_), dummy_buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    release_targets();
  }
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(as_osmesa(context_));
}

void GlContext::make_current() {
  if (OSMesaGetCurrentContext() == as_osmesa(context_)) return;
  if (!OSMesaMakeCurrent(as_osmesa(context_), dummy_buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
}

void GlContext::release_targets() {
  if (msaa_fbo_ != 0) glDeleteFramebuffers(1, &msaa_fbo_);
  if (msaa_rb_ != 0) glDeleteRenderbuffers(1, &msaa_rb_);
  if (resolve_fbo_ != 0) glDeleteFramebuffers(1, &resolve_fbo_);
  if (resolve_rb_ != 0) glDeleteRenderbuffers(1, &resolve_rb_);
  msaa_fbo_ = msaa_rb_ = resolve_fbo_ = resolve_rb_ = 0;
  width_ = height_ = 0;
  samples_ = -1;
}

void GlContext::begin_frame(int width, int height, int samples) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " out of range 1..16384");
  }
  make_current();
  samples = samples <= 1 ? 0 : std::min(samples, max_samples_);
  if (width != width_ || height != height_ || samples != samples_) {
    release_targets();
    auto make_target = [&](unsigned& fbo, unsigned& rb, int n) {
      glGenFramebuffers(1, &fbo);
      glGenRenderbuffers(1, &rb);
      glBindRenderbuffer(GL_RENDERBUFFER, rb);
      if (n > 0) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_RGBA8, width, height);
      } else {
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
      }
      glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("off-screen framebuffer incomplete");
      }
    };
    make_target(resolve_fbo_, resolve_rb_, 0);
    if (samples > 0) make_target(msaa_fbo_, msaa_rb_, samples);
    width_ = width;
    height_ = height;
    samples_ = samples;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 0 ? msaa_fbo_ : resolve_fbo_);
  glViewport(0, 0, width, height);
}

void GlContext::end_frame(Image& image) {
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  image.width = width_;
  image.height = height_;
  image.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
    throw std::runtime_error("OpenGL error " + std::to_string(error) + " while rendering");
  }
}

}  // namespace pitch::render
