#include "framebuffers.hpp"

#include <cstdio>

namespace agarre::sim::detail {
namespace {

GLuint renderbuffer(const GlFunctions& gl, GLenum format, int samples, int width, int height) {
  GLuint id = 0;
  gl.GenRenderbuffers(1, &id);
  gl.BindRenderbuffer(GL_RENDERBUFFER, id);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  return id;
}

std::string complete(const GlFunctions& gl, const char* what) {
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return {};
  return std::string("the ") + what + " framebuffer is incomplete (status 0x" + [&] {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%x", status);
    return std::string(hex);
  }() + ")";
}

void delete_renderbuffer(const GlFunctions& gl, GLuint& id) {
  if (id != 0) gl.DeleteRenderbuffers(1, &id);
  id = 0;
}

void delete_framebuffer(const GlFunctions& gl, GLuint& id) {
  if (id != 0) gl.DeleteFramebuffers(1, &id);
  id = 0;
}

}  // namespace

std::string Framebuffers::prepare(const GlFunctions& gl, int width, int height, int samples, bool with_ids) {
  if (width != width_ || height != height_ || samples != samples_) {
    destroy(gl);
    width_ = width;
    height_ = height;
    samples_ = samples;
  }
  std::string error;
  if (shade_fbo_ == 0) error = make_grey(gl);
  if (error.empty() && with_ids && id_fbo_ == 0) error = make_ids(gl);
  if (!error.empty()) destroy(gl);  // so that the next call starts again instead of using a broken target
  return error;
}

std::string Framebuffers::make_grey(const GlFunctions& gl) {
  shade_colour_ = renderbuffer(gl, GL_R8, samples_, width_, height_);
  shade_depth_ = renderbuffer(gl, GL_DEPTH_COMPONENT24, samples_, width_, height_);
  gl.GenFramebuffers(1, &shade_fbo_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, shade_fbo_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, shade_colour_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, shade_depth_);
  if (std::string error = complete(gl, "multisampled grey"); !error.empty()) return error;
  if (samples_ == 0) return {};  // drawn single-sampled: read straight from it, no resolve

  resolve_colour_ = renderbuffer(gl, GL_R8, 0, width_, height_);
  gl.GenFramebuffers(1, &resolve_fbo_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour_);
  return complete(gl, "resolved grey");
}

std::string Framebuffers::make_ids(const GlFunctions& gl) {
  id_depth_m_ = renderbuffer(gl, GL_R32F, 0, width_, height_);
  id_mask_ = renderbuffer(gl, GL_R16UI, 0, width_, height_);
  id_depth_buffer_ = renderbuffer(gl, GL_DEPTH_COMPONENT24, 0, width_, height_);
  gl.GenFramebuffers(1, &id_fbo_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, id_fbo_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, id_depth_m_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, id_mask_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, id_depth_buffer_);
  const GLenum targets[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  gl.DrawBuffers(2, targets);  // per-framebuffer state: set once
  return complete(gl, "depth and mask");
}

void Framebuffers::destroy(const GlFunctions& gl) {
  delete_framebuffer(gl, shade_fbo_);
  delete_framebuffer(gl, resolve_fbo_);
  delete_framebuffer(gl, id_fbo_);
  for (GLuint* id : {&shade_colour_, &shade_depth_, &resolve_colour_, &id_depth_m_, &id_mask_, &id_depth_buffer_}) {
    delete_renderbuffer(gl, *id);
  }
}

}  // namespace agarre::sim::detail
