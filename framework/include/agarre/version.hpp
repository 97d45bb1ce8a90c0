// The plugin ABI of agarre: what a plugin library and the host must agree on.
// Bump AGARRE_PLUGIN_ABI_VERSION whenever Component, ports, parameters or the plugin entry change layout.
#pragma once

#include <cstdint>

#define AGARRE_PLUGIN_ABI_VERSION 2u  // 2: pass-through dynamic outputs, safety components
#define AGARRE_PLUGIN_MAGIC 0x41475252u  // "AGRR"

namespace agarre {

// Plain C data read from a plugin before any C++ object crosses the boundary, so a
// library built for another ABI is refused without calling into it.
struct AbiStamp {
  std::uint32_t magic;
  std::uint32_t abi_version;
  std::uint32_t cxx_abi;          // _GLIBCXX_USE_CXX11_ABI (std::string layout)
  std::uint32_t compiler_major;   // __GNUC__ or __clang_major__: vtable/EH compatibility
  const char* framework_version;  // agarre release the plugin was built against
};

constexpr std::uint32_t kPluginAbiVersion = AGARRE_PLUGIN_ABI_VERSION;

inline constexpr AbiStamp current_abi_stamp(const char* framework_version) {
  return AbiStamp{AGARRE_PLUGIN_MAGIC, AGARRE_PLUGIN_ABI_VERSION,
#if defined(_GLIBCXX_USE_CXX11_ABI)
                  static_cast<std::uint32_t>(_GLIBCXX_USE_CXX11_ABI),
#else
                  1u,
#endif
#if defined(__clang__)
                  static_cast<std::uint32_t>(__clang_major__ + 1000),
#else
                  static_cast<std::uint32_t>(__GNUC__),
#endif
                  framework_version};
}

const char* framework_version();

}  // namespace agarre
