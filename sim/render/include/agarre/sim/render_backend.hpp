// Which offscreen OpenGL implementation renders the simulated cameras (issue 7 "Stereo head",
// docs/platform-notes.md, "Offscreen rendering"): no GPU and no X server are needed. "auto" tries EGL
// surfaceless, then the EGL device platform, then OSMesa.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace agarre::sim {

enum class RenderBackend {
  automatic,        // "auto": the first of the three below that gives an OpenGL 3.3 core context
  egl_surfaceless,  // "egl-surfaceless": eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA)
  egl_device,       // "egl-device": EGL_EXT_device_enumeration + EGL_PLATFORM_DEVICE_EXT
  osmesa,           // "osmesa": libOSMesa loaded with dlopen (never linked: it clashes with libGL)
};

// "auto", "egl-surfaceless", "egl-device", "osmesa".
const char* to_string(RenderBackend backend);
// The inverse of to_string(); nullopt for any other text.
std::optional<RenderBackend> parse_render_backend(std::string_view text);
// "auto, egl-surfaceless, egl-device, osmesa": for error messages about a bad option value.
const char* render_backend_choices();

struct RenderContextOptions {
  RenderBackend backend = RenderBackend::automatic;
  // llvmpipe (Mesa's software rasteriser) starts one thread per core; so that rendering does not
  // starve physics, LP_NUM_THREADS is set to this value before the first context is created,
  // unless the environment already sets it (the user's choice wins). 0 leaves it to Mesa.
  // llvmpipe reads it when a display (EGL) or the first context (OSMesa) is initialised: it is a
  // per-process setting in practice. setenv is not thread-safe: create the first renderer before
  // other threads read the environment, or export LP_NUM_THREADS.
  int llvmpipe_threads = 2;
  // The libraries to dlopen; empty: the usual sonames (libEGL.so.1; libOSMesa.so.8, .so.6, .so).
  // For tests of the failure path and unusual installations.
  std::string egl_library;
  std::string osmesa_library;
};

}  // namespace agarre::sim
