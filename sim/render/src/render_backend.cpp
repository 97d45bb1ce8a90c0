#include "agarre/sim/render_backend.hpp"

namespace agarre::sim {

const char* to_string(RenderBackend backend) {
  switch (backend) {
    case RenderBackend::automatic:
      return "auto";
    case RenderBackend::egl_surfaceless:
      return "egl-surfaceless";
    case RenderBackend::egl_device:
      return "egl-device";
    case RenderBackend::osmesa:
      return "osmesa";
  }
  return "unknown";
}

std::optional<RenderBackend> parse_render_backend(std::string_view text) {
  for (const RenderBackend backend : {RenderBackend::automatic, RenderBackend::egl_surfaceless,
                                      RenderBackend::egl_device, RenderBackend::osmesa}) {
    if (text == to_string(backend)) return backend;
  }
  return std::nullopt;
}

const char* render_backend_choices() { return "auto, egl-surfaceless, egl-device, osmesa"; }

}  // namespace agarre::sim
