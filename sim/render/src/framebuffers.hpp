// The render targets of one image size: a multisampled grey buffer with its depth buffer and the
// single-sampled buffer it is resolved into (the anti-aliased camera image; without
// multisampling the grey buffer is read directly), and, made on first use, the single-sampled
// depth-along-Z (R32F) and mask-id (R16UI) targets.
#pragma once

#include <string>

#include "gl_functions.hpp"

namespace agarre::sim::detail {

class Framebuffers final {
 public:
  // Makes (or keeps) targets of this size; with_ids adds the depth/mask targets. Error sentence or empty.
  std::string prepare(const GlFunctions& gl, int width, int height, int samples, bool with_ids);
  void destroy(const GlFunctions& gl);

  GLuint shade() const { return shade_fbo_; }
  bool multisampled() const { return samples_ > 0; }
  // Where the finished grey image is: the resolve target, or the grey buffer itself.
  GLuint resolved() const { return samples_ > 0 ? resolve_fbo_ : shade_fbo_; }
  GLuint ids() const { return id_fbo_; }

 private:
  std::string make_grey(const GlFunctions& gl);
  std::string make_ids(const GlFunctions& gl);

  int width_ = 0;
  int height_ = 0;
  int samples_ = 0;
  GLuint shade_fbo_ = 0, resolve_fbo_ = 0, id_fbo_ = 0;
  GLuint shade_colour_ = 0, shade_depth_ = 0, resolve_colour_ = 0;
  GLuint id_depth_m_ = 0, id_mask_ = 0, id_depth_buffer_ = 0;
};

}  // namespace agarre::sim::detail
