// One offscreen OpenGL context of one backend (EGL surfaceless, EGL device, OSMesa): made current
// and released around each use, and the source of GL function pointers.
#pragma once

#include <memory>
#include <string>

#include "agarre/sim/render_backend.hpp"

namespace agarre::sim::detail {

class Backend {
 public:
  virtual ~Backend() = default;
  virtual RenderBackend kind() const = 0;
  // Binds the context to the calling thread (no drawable: rendering goes to framebuffer objects).
  virtual bool make_current(std::string* error) = 0;
  // Unbinds it, so that another thread may bind it next (EGL refuses a context current elsewhere).
  virtual void release() = 0;
  virtual void* proc_address(const char* name) = 0;
  // Where the context comes from, for reports: "EGL 1.5 (Mesa Project), device 0 of 1".
  virtual std::string detail() const = 0;
};

struct BackendAttempt {
  std::unique_ptr<Backend> backend;
  std::string error;  // why there is no backend: a sentence without the backend's name
};

BackendAttempt create_egl_backend(RenderBackend kind, const RenderContextOptions& options);  // surfaceless or device
BackendAttempt create_osmesa_backend(const RenderContextOptions& options);

}  // namespace agarre::sim::detail
