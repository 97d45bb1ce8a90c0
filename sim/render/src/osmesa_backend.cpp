// OSMesa, the last fallback: Mesa's off-screen library, opened with dlopen (linking it next to
// libGL or libOpenGL makes their gl* symbols clash) and asked for an OpenGL 3.3 core context.
// osmesa.h is not included: it pulls GL/gl.h, which conflicts with GL/glcorearb.h; the few
// constants below are those of osmesa.h (Mesa 11.2 and later).
#include <dlfcn.h>

#include <array>
#include <map>
#include <mutex>
#include <string>

#include "backend.hpp"

namespace agarre::sim::detail {
namespace {

using OSMesaContext = struct osmesa_context*;
using CreateContextAttribsFn = OSMesaContext (*)(const int* attributes, OSMesaContext share);
using DestroyContextFn = void (*)(OSMesaContext);
using MakeCurrentFn = unsigned char (*)(OSMesaContext, void* buffer, unsigned type, int width, int height);
using GetProcAddressFn = void* (*)(const char* name);

constexpr int kOsmesaRgba = 0x1908;  // GL_RGBA
constexpr int kOsmesaFormat = 0x22;
constexpr int kOsmesaDepthBits = 0x30;
constexpr int kOsmesaStencilBits = 0x31;
constexpr int kOsmesaAccumBits = 0x32;
constexpr int kOsmesaProfile = 0x33;
constexpr int kOsmesaCoreProfile = 0x34;
constexpr int kOsmesaContextMajorVersion = 0x36;
constexpr int kOsmesaContextMinorVersion = 0x37;
constexpr unsigned kGlUnsignedByte = 0x1401;

struct OsmesaLibrary {
  std::string error;
  std::string name;
  CreateContextAttribsFn CreateContextAttribs = nullptr;
  DestroyContextFn DestroyContext = nullptr;
  MakeCurrentFn MakeCurrent = nullptr;
  GetProcAddressFn GetProcAddress = nullptr;
};

// Loaded once per process and never unloaded (as libEGL); one library per requested name.
const OsmesaLibrary& osmesa_library(const std::string& requested) {
  static std::mutex mutex;
  static std::map<std::string, OsmesaLibrary> libraries;
  const std::lock_guard lock(mutex);
  const auto found = libraries.find(requested);
  if (found != libraries.end()) return found->second;
  OsmesaLibrary& osmesa = libraries[requested];
  void* handle = nullptr;
  std::string tried;
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
    const std::string candidate = requested.empty() ? name : requested;
    handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle != nullptr) {
      osmesa.name = candidate;
      break;
    }
    const char* why = dlerror();
    tried += (tried.empty() ? "" : "; ") + std::string(why != nullptr ? why : candidate + ": dlopen failed");
    if (!requested.empty()) break;
  }
  if (handle == nullptr) {
    osmesa.error = "cannot load libOSMesa (" + tried + "; install libosmesa6)";
    return osmesa;
  }
  osmesa.CreateContextAttribs = reinterpret_cast<CreateContextAttribsFn>(dlsym(handle, "OSMesaCreateContextAttribs"));
  osmesa.DestroyContext = reinterpret_cast<DestroyContextFn>(dlsym(handle, "OSMesaDestroyContext"));
  osmesa.MakeCurrent = reinterpret_cast<MakeCurrentFn>(dlsym(handle, "OSMesaMakeCurrent"));
  osmesa.GetProcAddress = reinterpret_cast<GetProcAddressFn>(dlsym(handle, "OSMesaGetProcAddress"));
  if (!osmesa.CreateContextAttribs || !osmesa.DestroyContext || !osmesa.MakeCurrent || !osmesa.GetProcAddress) {
    osmesa.error = osmesa.name + " lacks OSMesaCreateContextAttribs, OSMesaDestroyContext, OSMesaMakeCurrent or "
                                 "OSMesaGetProcAddress (Mesa 11.2 or later is needed)";
  }
  return osmesa;
}

class OsmesaBackend final : public Backend {
 public:
  OsmesaBackend(const OsmesaLibrary& osmesa, OSMesaContext context) : osmesa_(osmesa), context_(context) {}
  ~OsmesaBackend() override {
    osmesa_.MakeCurrent(nullptr, nullptr, 0, 0, 0);
    osmesa_.DestroyContext(context_);
  }
  OsmesaBackend(const OsmesaBackend&) = delete;
  OsmesaBackend& operator=(const OsmesaBackend&) = delete;

  RenderBackend kind() const override { return RenderBackend::osmesa; }
  // OSMesa needs a colour buffer to make a context current; rendering goes to framebuffer
  // objects, so a 1x1 one does.
  bool make_current(std::string* error) override {
    if (osmesa_.MakeCurrent(context_, pixel_.data(), kGlUnsignedByte, 1, 1) != 0) return true;
    if (error != nullptr) *error = "OSMesaMakeCurrent failed";
    return false;
  }
  void release() override { osmesa_.MakeCurrent(nullptr, nullptr, 0, 0, 0); }
  void* proc_address(const char* name) override { return osmesa_.GetProcAddress(name); }
  std::string detail() const override { return "OSMesa (" + osmesa_.name + ")"; }

 private:
  const OsmesaLibrary& osmesa_;
  OSMesaContext context_;
  std::array<unsigned char, 4> pixel_{};
};

}  // namespace

BackendAttempt create_osmesa_backend(const RenderContextOptions& options) {
  const OsmesaLibrary& osmesa = osmesa_library(options.osmesa_library);
  if (!osmesa.error.empty()) return {nullptr, osmesa.error};
  const int attributes[] = {kOsmesaFormat, kOsmesaRgba, kOsmesaDepthBits, 0, kOsmesaStencilBits, 0,
                            kOsmesaAccumBits, 0, kOsmesaProfile, kOsmesaCoreProfile,
                            kOsmesaContextMajorVersion, 3, kOsmesaContextMinorVersion, 3, 0};
  OSMesaContext context = osmesa.CreateContextAttribs(attributes, nullptr);
  if (context == nullptr) return {nullptr, "OSMesaCreateContextAttribs for OpenGL 3.3 core failed"};
  return {std::make_unique<OsmesaBackend>(osmesa, context), {}};
}

}  // namespace agarre::sim::detail
