// The renderer's OpenGL context: the first backend that works (in the order of RenderBackend),
// its GL function table, and the mutex that serialises its use. The simulation's components may
// step on any thread of the executor's pool, so every use binds the context to the calling thread
// and releases it at the end (EGL refuses to bind a context that is current on another thread).
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "agarre/sim/render_backend.hpp"
#include "backend.hpp"
#include "gl_functions.hpp"

namespace agarre::sim::detail {

class GlContext final {
 public:
  struct Created {
    std::unique_ptr<GlContext> context;
    std::string error;  // names each backend tried and why it failed
  };
  static Created create(const RenderContextOptions& options);

  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  RenderBackend backend() const { return backend_->kind(); }
  // "egl-surfaceless: EGL 1.5 (Mesa Project); OpenGL 4.5 (Core Profile) Mesa 22.3.6; llvmpipe (...)"
  const std::string& description() const { return description_; }

  // Holds the mutex and keeps the context current on this thread while it lives.
  class Scope final {
   public:
    explicit Scope(GlContext& context);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    const GlFunctions& gl() const { return context_.gl_; }

   private:
    GlContext& context_;
    std::lock_guard<std::mutex> lock_;
    std::string error_;
  };

 private:
  explicit GlContext(std::unique_ptr<Backend> backend) : backend_(std::move(backend)) {}

  std::unique_ptr<Backend> backend_;
  GlFunctions gl_;
  std::string description_;
  std::mutex mutex_;
};

// Sets LP_NUM_THREADS to `threads` unless the environment sets it or threads <= 0.
void apply_llvmpipe_threads(int threads);

}  // namespace agarre::sim::detail
