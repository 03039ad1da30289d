// pitch::render OSMesa loader: libOSMesa (and the LLVM it pulls in, about 50 MB resident)
// is loaded with dlopen the first time a GL context is made, not at program start, so the
// commands that never draw (train without --render, simulate, eval) do not pay for it.
// This file defines the GL and OSMesa entry points the renderer calls as trampolines into the
// library; the table of function pointers is filled once (std::call_once) and never changes.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>

#include "render/gl_loader.h"

namespace pitch::render::detail {
namespace {

struct GlApi {
  OSMesaContext (*OSMesaCreateContextExt)(GLenum format, GLint depthBits, GLint stencilBits,
                                          GLint accumBits, OSMesaContext sharelist) = nullptr;
  void (*OSMesaDestroyContext)(OSMesaContext ctx) = nullptr;
  OSMesaContext (*OSMesaGetCurrentContext)(void) = nullptr;
  GLboolean (*OSMesaMakeCurrent)(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                 GLsizei height) = nullptr;
  void (*glBegin)(GLenum mode) = nullptr;
  void (*glBindFramebuffer)(GLenum target, GLuint framebuffer) = nullptr;
  void (*glBindRenderbuffer)(GLenum target, GLuint renderbuffer) = nullptr;
  void (*glBindTexture)(GLenum target, GLuint texture) = nullptr;
  void (*glBlendFuncSeparate)(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha,
                              GLenum dfactorAlpha) = nullptr;
  void (*glBlitFramebuffer)(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0,
                            GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask,
                            GLenum filter) = nullptr;
  GLenum (*glCheckFramebufferStatus)(GLenum target) = nullptr;
  void (*glClear)(GLbitfield mask) = nullptr;
  void (*glClearColor)(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) = nullptr;
  void (*glColor4f)(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) = nullptr;
  void (*glColorPointer)(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) = nullptr;
  void (*glDeleteFramebuffers)(GLsizei n, const GLuint* framebuffers) = nullptr;
  void (*glDeleteRenderbuffers)(GLsizei n, const GLuint* renderbuffers) = nullptr;
  void (*glDeleteTextures)(GLsizei n, const GLuint* textures) = nullptr;
  void (*glDisable)(GLenum cap) = nullptr;
  void (*glDisableClientState)(GLenum cap) = nullptr;
  void (*glDrawArrays)(GLenum mode, GLint first, GLsizei count) = nullptr;
  void (*glEnable)(GLenum cap) = nullptr;
  void (*glEnableClientState)(GLenum cap) = nullptr;
  void (*glEnd)(void) = nullptr;
  void (*glFramebufferRenderbuffer)(GLenum target, GLenum attachment, GLenum renderbuffertarget,
                                    GLuint renderbuffer) = nullptr;
  void (*glGenFramebuffers)(GLsizei n, GLuint* framebuffers) = nullptr;
  void (*glGenRenderbuffers)(GLsizei n, GLuint* renderbuffers) = nullptr;
  void (*glGenTextures)(GLsizei n, GLuint* textures) = nullptr;
  GLenum (*glGetError)(void) = nullptr;
  void (*glGetIntegerv)(GLenum pname, GLint* params) = nullptr;
  const GLubyte* (*glGetString)(GLenum name) = nullptr;
  void (*glLoadIdentity)(void) = nullptr;
  void (*glMatrixMode)(GLenum mode) = nullptr;
  void (*glOrtho)(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top, GLdouble near_val,
                  GLdouble far_val) = nullptr;
  void (*glPixelStorei)(GLenum pname, GLint param) = nullptr;
  void (*glReadPixels)(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                       GLvoid* pixels) = nullptr;
  void (*glRenderbufferStorage)(GLenum target, GLenum internalformat, GLsizei width,
                                GLsizei height) = nullptr;
  void (*glRenderbufferStorageMultisample)(GLenum target, GLsizei samples, GLenum internalformat,
                                           GLsizei width, GLsizei height) = nullptr;
  void (*glShadeModel)(GLenum mode) = nullptr;
  void (*glTexCoord2f)(GLfloat s, GLfloat t) = nullptr;
  void (*glTexEnvi)(GLenum target, GLenum pname, GLint param) = nullptr;
  void (*glTexImage2D)(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                       GLsizei height, GLint border, GLenum format, GLenum type,
                       const GLvoid* pixels) = nullptr;
  void (*glTexParameteri)(GLenum target, GLenum pname, GLint param) = nullptr;
  void (*glVertex2d)(GLdouble x, GLdouble y) = nullptr;
  void (*glVertexPointer)(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) = nullptr;
  void (*glViewport)(GLint x, GLint y, GLsizei width, GLsizei height) = nullptr;
};

template <typename F>
void resolve(void* handle, const char* name, F& out) {
  out = reinterpret_cast<F>(::dlsym(handle, name));
  if (!out)
    throw std::runtime_error(std::string("OSMesa: ") + PITCH_OSMESA_LIBRARY + " lacks " + name);
}

GlApi load() {
  void* h = ::dlopen(PITCH_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const char* why = ::dlerror();
    throw std::runtime_error(std::string("cannot load OSMesa (") + PITCH_OSMESA_LIBRARY +
                             "): " + (why ? why : "unknown error") + "; install libosmesa6");
  }
  GlApi t;
  resolve(h, "OSMesaCreateContextExt", t.OSMesaCreateContextExt);
  resolve(h, "OSMesaDestroyContext", t.OSMesaDestroyContext);
  resolve(h, "OSMesaGetCurrentContext", t.OSMesaGetCurrentContext);
  resolve(h, "OSMesaMakeCurrent", t.OSMesaMakeCurrent);
  resolve(h, "glBegin", t.glBegin);
  resolve(h, "glBindFramebuffer", t.glBindFramebuffer);
  resolve(h, "glBindRenderbuffer", t.glBindRenderbuffer);
  resolve(h, "glBindTexture", t.glBindTexture);
  resolve(h, "glBlendFuncSeparate", t.glBlendFuncSeparate);
  resolve(h, "glBlitFramebuffer", t.glBlitFramebuffer);
  resolve(h, "glCheckFramebufferStatus", t.glCheckFramebufferStatus);
  resolve(h, "glClear", t.glClear);
  resolve(h, "glClearColor", t.glClearColor);
  resolve(h, "glColor4f", t.glColor4f);
  resolve(h, "glColorPointer", t.glColorPointer);
  resolve(h, "glDeleteFramebuffers", t.glDeleteFramebuffers);
  resolve(h, "glDeleteRenderbuffers", t.glDeleteRenderbuffers);
  resolve(h, "glDeleteTextures", t.glDeleteTextures);
  resolve(h, "glDisable", t.glDisable);
  resolve(h, "glDisableClientState", t.glDisableClientState);
  resolve(h, "glDrawArrays", t.glDrawArrays);
  resolve(h, "glEnable", t.glEnable);
  resolve(h, "glEnableClientState", t.glEnableClientState);
  resolve(h, "glEnd", t.glEnd);
  resolve(h, "glFramebufferRenderbuffer", t.glFramebufferRenderbuffer);
  resolve(h, "glGenFramebuffers", t.glGenFramebuffers);
  resolve(h, "glGenRenderbuffers", t.glGenRenderbuffers);
  resolve(h, "glGenTextures", t.glGenTextures);
  resolve(h, "glGetError", t.glGetError);
  resolve(h, "glGetIntegerv", t.glGetIntegerv);
  resolve(h, "glGetString", t.glGetString);
  resolve(h, "glLoadIdentity", t.glLoadIdentity);
  resolve(h, "glMatrixMode", t.glMatrixMode);
  resolve(h, "glOrtho", t.glOrtho);
  resolve(h, "glPixelStorei", t.glPixelStorei);
  resolve(h, "glReadPixels", t.glReadPixels);
  resolve(h, "glRenderbufferStorage", t.glRenderbufferStorage);
  resolve(h, "glRenderbufferStorageMultisample", t.glRenderbufferStorageMultisample);
  resolve(h, "glShadeModel", t.glShadeModel);
  resolve(h, "glTexCoord2f", t.glTexCoord2f);
  resolve(h, "glTexEnvi", t.glTexEnvi);
  resolve(h, "glTexImage2D", t.glTexImage2D);
  resolve(h, "glTexParameteri", t.glTexParameteri);
  resolve(h, "glVertex2d", t.glVertex2d);
  resolve(h, "glVertexPointer", t.glVertexPointer);
  resolve(h, "glViewport", t.glViewport);
  return t;
}

const GlApi& gl_api() {
  static std::once_flag once;
  static GlApi api;
  static std::string error;
  std::call_once(once, [] {
    try {
      api = load();
    } catch (const std::exception& e) {
      error = e.what();
    }
  });
  if (!error.empty()) throw std::runtime_error(error);
  return api;
}

}  // namespace

void load_osmesa() {
  gl_api();
}

}  // namespace pitch::render::detail

extern "C" {
OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                GLint accumBits, OSMesaContext sharelist) {
  return pitch::render::detail::gl_api().OSMesaCreateContextExt(format, depthBits, stencilBits,
                                                                accumBits, sharelist);
}
void GLAPIENTRY OSMesaDestroyContext(OSMesaContext ctx) {
  pitch::render::detail::gl_api().OSMesaDestroyContext(ctx);
}
OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) {
  return pitch::render::detail::gl_api().OSMesaGetCurrentContext();
}
GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext ctx, void* buffer, GLenum type, GLsizei width,
                                       GLsizei height) {
  return pitch::render::detail::gl_api().OSMesaMakeCurrent(ctx, buffer, type, width, height);
}
void GLAPIENTRY glBegin(GLenum mode) {
  pitch::render::detail::gl_api().glBegin(mode);
}
void GLAPIENTRY glBindFramebuffer(GLenum target, GLuint framebuffer) {
  pitch::render::detail::gl_api().glBindFramebuffer(target, framebuffer);
}
void GLAPIENTRY glBindRenderbuffer(GLenum target, GLuint renderbuffer) {
  pitch::render::detail::gl_api().glBindRenderbuffer(target, renderbuffer);
}
void GLAPIENTRY glBindTexture(GLenum target, GLuint texture) {
  pitch::render::detail::gl_api().glBindTexture(target, texture);
}
void GLAPIENTRY glBlendFuncSeparate(GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha,
                                    GLenum dfactorAlpha) {
  pitch::render::detail::gl_api().glBlendFuncSeparate(sfactorRGB, dfactorRGB, sfactorAlpha,
                                                      dfactorAlpha);
}
void GLAPIENTRY glBlitFramebuffer(GLint srcX0, GLint srcY0, GLint srcX1, GLint srcY1, GLint dstX0,
                                  GLint dstY0, GLint dstX1, GLint dstY1, GLbitfield mask,
                                  GLenum filter) {
  pitch::render::detail::gl_api().glBlitFramebuffer(srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1,
                                                    dstY1, mask, filter);
}
GLenum GLAPIENTRY glCheckFramebufferStatus(GLenum target) {
  return pitch::render::detail::gl_api().glCheckFramebufferStatus(target);
}
void GLAPIENTRY glClear(GLbitfield mask) {
  pitch::render::detail::gl_api().glClear(mask);
}
void GLAPIENTRY glClearColor(GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha) {
  pitch::render::detail::gl_api().glClearColor(red, green, blue, alpha);
}
void GLAPIENTRY glColor4f(GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha) {
  pitch::render::detail::gl_api().glColor4f(red, green, blue, alpha);
}
void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  pitch::render::detail::gl_api().glColorPointer(size, type, stride, ptr);
}
void GLAPIENTRY glDeleteFramebuffers(GLsizei n, const GLuint* framebuffers) {
  pitch::render::detail::gl_api().glDeleteFramebuffers(n, framebuffers);
}
void GLAPIENTRY glDeleteRenderbuffers(GLsizei n, const GLuint* renderbuffers) {
  pitch::render::detail::gl_api().glDeleteRenderbuffers(n, renderbuffers);
}
void GLAPIENTRY glDeleteTextures(GLsizei n, const GLuint* textures) {
  pitch::render::detail::gl_api().glDeleteTextures(n, textures);
}
void GLAPIENTRY glDisable(GLenum cap) {
  pitch::render::detail::gl_api().glDisable(cap);
}
void GLAPIENTRY glDisableClientState(GLenum cap) {
  pitch::render::detail::gl_api().glDisableClientState(cap);
}
void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  pitch::render::detail::gl_api().glDrawArrays(mode, first, count);
}
void GLAPIENTRY glEnable(GLenum cap) {
  pitch::render::detail::gl_api().glEnable(cap);
}
void GLAPIENTRY glEnableClientState(GLenum cap) {
  pitch::render::detail::gl_api().glEnableClientState(cap);
}
void GLAPIENTRY glEnd(void) {
  pitch::render::detail::gl_api().glEnd();
}
void GLAPIENTRY glFramebufferRenderbuffer(GLenum target, GLenum attachment,
                                          GLenum renderbuffertarget, GLuint renderbuffer) {
  pitch::render::detail::gl_api().glFramebufferRenderbuffer(target, attachment, renderbuffertarget,
                                                            renderbuffer);
}
void GLAPIENTRY glGenFramebuffers(GLsizei n, GLuint* framebuffers) {
  pitch::render::detail::gl_api().glGenFramebuffers(n, framebuffers);
}
void GLAPIENTRY glGenRenderbuffers(GLsizei n, GLuint* renderbuffers) {
  pitch::render::detail::gl_api().glGenRenderbuffers(n, renderbuffers);
}
void GLAPIENTRY glGenTextures(GLsizei n, GLuint* textures) {
  pitch::render::detail::gl_api().glGenTextures(n, textures);
}
GLenum GLAPIENTRY glGetError(void) {
  return pitch::render::detail::gl_api().glGetError();
}
void GLAPIENTRY glGetIntegerv(GLenum pname, GLint* params) {
  pitch::render::detail::gl_api().glGetIntegerv(pname, params);
}
const GLubyte* GLAPIENTRY glGetString(GLenum name) {
  return pitch::render::detail::gl_api().glGetString(name);
}
void GLAPIENTRY glLoadIdentity(void) {
  pitch::render::detail::gl_api().glLoadIdentity();
}
void GLAPIENTRY glMatrixMode(GLenum mode) {
  pitch::render::detail::gl_api().glMatrixMode(mode);
}
void GLAPIENTRY glOrtho(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                        GLdouble near_val, GLdouble far_val) {
  pitch::render::detail::gl_api().glOrtho(left, right, bottom, top, near_val, far_val);
}
void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) {
  pitch::render::detail::gl_api().glPixelStorei(pname, param);
}
void GLAPIENTRY glReadPixels(GLint x, GLint y, GLsizei width, GLsizei height, GLenum format,
                             GLenum type, GLvoid* pixels) {
  pitch::render::detail::gl_api().glReadPixels(x, y, width, height, format, type, pixels);
}
void GLAPIENTRY glRenderbufferStorage(GLenum target, GLenum internalformat, GLsizei width,
                                      GLsizei height) {
  pitch::render::detail::gl_api().glRenderbufferStorage(target, internalformat, width, height);
}
void GLAPIENTRY glRenderbufferStorageMultisample(GLenum target, GLsizei samples,
                                                 GLenum internalformat, GLsizei width,
                                                 GLsizei height) {
  pitch::render::detail::gl_api().glRenderbufferStorageMultisample(target, samples, internalformat,
                                                                   width, height);
}
void GLAPIENTRY glShadeModel(GLenum mode) {
  pitch::render::detail::gl_api().glShadeModel(mode);
}
void GLAPIENTRY glTexCoord2f(GLfloat s, GLfloat t) {
  pitch::render::detail::gl_api().glTexCoord2f(s, t);
}
void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  pitch::render::detail::gl_api().glTexEnvi(target, pname, param);
}
void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width,
                             GLsizei height, GLint border, GLenum format, GLenum type,
                             const GLvoid* pixels) {
  pitch::render::detail::gl_api().glTexImage2D(target, level, internalFormat, width, height, border,
                                               format, type, pixels);
}
void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  pitch::render::detail::gl_api().glTexParameteri(target, pname, param);
}
void GLAPIENTRY glVertex2d(GLdouble x, GLdouble y) {
  pitch::render::detail::gl_api().glVertex2d(x, y);
}
void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid* ptr) {
  pitch::render::detail::gl_api().glVertexPointer(size, type, stride, ptr);
}
void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
  pitch::render::detail::gl_api().glViewport(x, y, width, height);
}
}
