// EGL without a window system: the Mesa surfaceless platform or the device platform, an OpenGL
// 3.3 core context made current with no surface (EGL_KHR_surfaceless_context). libEGL is opened
// with dlopen so that the library links no GL library at all.
#define EGL_NO_X11
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "backend.hpp"

namespace agarre::sim::detail {
namespace {

std::string egl_error_name(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "EGL error " + std::to_string(code);
  }
}

bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t space = rest.find(' ');
    if (rest.substr(0, space) == name) return true;
    if (space == std::string_view::npos) break;
    rest.remove_prefix(space + 1);
  }
  return false;
}

// The entry points of one libEGL, loaded once per process and never unloaded (unloading a GL
// library under live contexts is undefined; a plugin may be unloaded, libEGL stays).
struct EglLibrary {
  std::string error;  // set when the library or one of its functions is missing
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT = nullptr;  // EGL_EXT_platform_base
  PFNEGLQUERYDEVICESEXTPROC QueryDevicesEXT = nullptr;              // EGL_EXT_device_enumeration
  const char* client_extensions = nullptr;

  std::string last_error() const { return egl_error_name(GetError()); }
};

const EglLibrary& egl_library(const std::string& requested) {
  static std::mutex mutex;
  static std::map<std::string, EglLibrary> libraries;
  const std::string name = requested.empty() ? "libEGL.so.1" : requested;
  const std::lock_guard lock(mutex);
  const auto found = libraries.find(name);
  if (found != libraries.end()) return found->second;
  EglLibrary& egl = libraries[name];
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    egl.error = "cannot load " + name + " (" + (why != nullptr ? why : "dlopen failed") + "; install libegl1 and libegl-mesa0)";
    return egl;
  }
  std::string missing;
  auto symbol = [&](auto& pointer, const char* symbol_name) {
    pointer = reinterpret_cast<std::remove_reference_t<decltype(pointer)>>(dlsym(handle, symbol_name));
    if (pointer == nullptr) missing += std::string(missing.empty() ? "" : ", ") + symbol_name;
  };
  symbol(egl.GetProcAddress, "eglGetProcAddress");
  symbol(egl.GetError, "eglGetError");
  symbol(egl.Initialize, "eglInitialize");
  symbol(egl.Terminate, "eglTerminate");
  symbol(egl.QueryString, "eglQueryString");
  symbol(egl.BindAPI, "eglBindAPI");
  symbol(egl.ChooseConfig, "eglChooseConfig");
  symbol(egl.CreateContext, "eglCreateContext");
  symbol(egl.DestroyContext, "eglDestroyContext");
  symbol(egl.MakeCurrent, "eglMakeCurrent");
  if (!missing.empty()) {
    egl.error = name + " lacks " + missing;
    return egl;
  }
  egl.client_extensions = egl.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  egl.GetPlatformDisplayEXT =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(egl.GetProcAddress("eglGetPlatformDisplayEXT"));
  egl.QueryDevicesEXT = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl.GetProcAddress("eglQueryDevicesEXT"));
  return egl;
}

// eglInitialize/eglTerminate are not reference-counted and a display is one per process: count
// the contexts on each display, so that the last one terminates it (which lets a later context
// start llvmpipe again with another LP_NUM_THREADS) and no other is cut off.
std::mutex display_mutex;
std::map<EGLDisplay, int> display_users;

bool acquire_display(const EglLibrary& egl, EGLDisplay display, std::string* version, std::string* error) {
  const std::lock_guard lock(display_mutex);
  EGLint major = 0;
  EGLint minor = 0;
  if (display_users[display] == 0 && egl.Initialize(display, &major, &minor) != EGL_TRUE) {
    *error = "eglInitialize failed (" + egl.last_error() + ")";
    display_users.erase(display);
    return false;
  }
  ++display_users[display];
  const char* v = egl.QueryString(display, EGL_VERSION);
  *version = v != nullptr ? v : "unknown version";
  return true;
}

void release_display(const EglLibrary& egl, EGLDisplay display) {
  const std::lock_guard lock(display_mutex);
  if (--display_users[display] == 0) {
    egl.Terminate(display);
    display_users.erase(display);
  }
}

class EglBackend final : public Backend {
 public:
  EglBackend(const EglLibrary& egl, RenderBackend kind, EGLDisplay display, EGLContext context, std::string detail)
      : egl_(egl), kind_(kind), display_(display), context_(context), detail_(std::move(detail)) {}
  ~EglBackend() override {
    egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl_.DestroyContext(display_, context_);
    release_display(egl_, display_);
  }
  EglBackend(const EglBackend&) = delete;
  EglBackend& operator=(const EglBackend&) = delete;

  RenderBackend kind() const override { return kind_; }
  bool make_current(std::string* error) override {
    if (egl_.BindAPI(EGL_OPENGL_API) == EGL_TRUE &&
        egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE) {
      return true;
    }
    if (error != nullptr) *error = "eglMakeCurrent failed (" + egl_.last_error() + ")";
    return false;
  }
  void release() override { egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }
  void* proc_address(const char* name) override { return reinterpret_cast<void*>(egl_.GetProcAddress(name)); }
  std::string detail() const override { return detail_; }

 private:
  const EglLibrary& egl_;
  RenderBackend kind_;
  EGLDisplay display_;
  EGLContext context_;
  std::string detail_;
};

// An OpenGL 3.3 core context on an initialised display, or the reason why not.
BackendAttempt make_context(const EglLibrary& egl, RenderBackend kind, EGLDisplay display, const std::string& where) {
  BackendAttempt attempt;
  std::string version;
  if (!acquire_display(egl, display, &version, &attempt.error)) return attempt;
  auto fail = [&](std::string why) {
    release_display(egl, display);
    attempt.error = std::move(why);
    return std::move(attempt);
  };
  if (!has_extension(egl.QueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
    return fail("the display lacks EGL_KHR_surfaceless_context");
  }
  if (egl.BindAPI(EGL_OPENGL_API) != EGL_TRUE) return fail("eglBindAPI(EGL_OPENGL_API) failed (" + egl.last_error() + ")");
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  if (egl.ChooseConfig(display, config_attributes, &config, 1, &config_count) != EGL_TRUE || config_count < 1) {
    return fail("no EGL configuration supports desktop OpenGL (" + egl.last_error() + ")");
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext context = egl.CreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) return fail("eglCreateContext for OpenGL 3.3 core failed (" + egl.last_error() + ")");
  const char* vendor = egl.QueryString(display, EGL_VENDOR);
  attempt.backend = std::make_unique<EglBackend>(
      egl, kind, display, context, "EGL " + version + " (" + (vendor != nullptr ? vendor : "unknown vendor") + ")" + where);
  return attempt;
}

}  // namespace

BackendAttempt create_egl_backend(RenderBackend kind, const RenderContextOptions& options) {
  const EglLibrary& egl = egl_library(options.egl_library);
  if (!egl.error.empty()) return {nullptr, egl.error};
  if (egl.GetPlatformDisplayEXT == nullptr || !has_extension(egl.client_extensions, "EGL_EXT_platform_base")) {
    return {nullptr, "libEGL lacks EGL_EXT_platform_base (eglGetPlatformDisplayEXT)"};
  }
  if (kind == RenderBackend::egl_surfaceless) {
    if (!has_extension(egl.client_extensions, "EGL_MESA_platform_surfaceless")) {
      return {nullptr, "libEGL lacks EGL_MESA_platform_surfaceless"};
    }
    EGLDisplay display = egl.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) return {nullptr, "eglGetPlatformDisplayEXT failed (" + egl.last_error() + ")"};
    return make_context(egl, kind, display, "");
  }
  if (egl.QueryDevicesEXT == nullptr || !has_extension(egl.client_extensions, "EGL_EXT_device_enumeration") ||
      !has_extension(egl.client_extensions, "EGL_EXT_platform_device")) {
    return {nullptr, "libEGL lacks EGL_EXT_device_enumeration or EGL_EXT_platform_device"};
  }
  EGLint count = 0;
  if (egl.QueryDevicesEXT(0, nullptr, &count) != EGL_TRUE || count < 1) {
    return {nullptr, "eglQueryDevicesEXT found no device (" + egl.last_error() + ")"};
  }
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  egl.QueryDevicesEXT(count, devices.data(), &count);
  std::string why;
  for (EGLint i = 0; i < count; ++i) {
    const std::string where = ", device " + std::to_string(i) + " of " + std::to_string(count);
    EGLDisplay display = egl.GetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)], nullptr);
    if (display == EGL_NO_DISPLAY) {
      why += (why.empty() ? "" : "; ") + std::string("device ") + std::to_string(i) + ": no display (" + egl.last_error() + ")";
      continue;
    }
    BackendAttempt attempt = make_context(egl, kind, display, where);
    if (attempt.backend) return attempt;
    why += (why.empty() ? "" : "; ") + std::string("device ") + std::to_string(i) + ": " + attempt.error;
  }
  return {nullptr, why};
}

}  // namespace agarre::sim::detail
