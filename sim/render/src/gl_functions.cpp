#include "gl_functions.hpp"

namespace agarre::sim::detail {

std::string load_gl_functions(const ProcAddressLoader& loader, GlFunctions& gl) {
  std::string missing;
#define AGARRE_GL_LOAD(name, upper)                                       \
  gl.name = reinterpret_cast<PFNGL##upper##PROC>(loader("gl" #name));     \
  if (gl.name == nullptr) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
  AGARRE_GL_FUNCTIONS(AGARRE_GL_LOAD)
#undef AGARRE_GL_LOAD
  if (missing.empty()) return {};
  return "the OpenGL library does not provide " + missing;
}

}  // namespace agarre::sim::detail
