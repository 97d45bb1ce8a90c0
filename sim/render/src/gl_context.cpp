#include "gl_context.hpp"

#include <cstdlib>
#include <vector>

namespace agarre::sim::detail {

void apply_llvmpipe_threads(int threads) {
  if (threads <= 0) return;
  // overwrite = 0: a value the user exported wins.
  setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 0);
}

GlContext::Created GlContext::create(const RenderContextOptions& options) {
  apply_llvmpipe_threads(options.llvmpipe_threads);
  std::vector<RenderBackend> order{options.backend};
  if (options.backend == RenderBackend::automatic) {
    order = {RenderBackend::egl_surfaceless, RenderBackend::egl_device, RenderBackend::osmesa};
  }
  std::string failures;
  for (const RenderBackend kind : order) {
    BackendAttempt attempt =
        kind == RenderBackend::osmesa ? create_osmesa_backend(options) : create_egl_backend(kind, options);
    std::string why = attempt.error;
    if (attempt.backend) {
      std::unique_ptr<GlContext> context(new GlContext(std::move(attempt.backend)));
      if (context->backend_->make_current(&why)) {
        why = load_gl_functions([&](const char* name) { return context->backend_->proc_address(name); }, context->gl_);
        if (why.empty()) {
          GLint major = 0;
          GLint minor = 0;
          context->gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
          context->gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
          auto text = [&](GLenum name) {
            const GLubyte* s = context->gl_.GetString(name);
            return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
          };
          if (major * 10 + minor >= 33) {
            context->description_ = std::string(to_string(kind)) + ": " + context->backend_->detail() + "; OpenGL " +
                                    text(GL_VERSION) + "; " + text(GL_RENDERER);
          } else {
            why = "the context has OpenGL " + std::to_string(major) + "." + std::to_string(minor) + ", 3.3 is needed";
          }
        }
        context->backend_->release();
        if (why.empty()) return {std::move(context), {}};
      }
    }
    failures += (failures.empty() ? "" : "; ") + std::string(to_string(kind)) + ": " + why;
  }
  return {nullptr, "no offscreen OpenGL 3.3 context could be created (backend option \"" +
                       std::string(to_string(options.backend)) + "\"): " + failures};
}

GlContext::Scope::Scope(GlContext& context) : context_(context), lock_(context.mutex_) {
  if (!context_.backend_->make_current(&error_) && error_.empty()) error_ = "the context could not be made current";
}

GlContext::Scope::~Scope() { context_.backend_->release(); }

}  // namespace agarre::sim::detail
