// Shared by the format fuzz targets: the input as a file (for readers that take a path), and
// the rule every reader must keep: a result or messages, never both, never neither.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

namespace agarre::fuzz {

// The input written to a file of this process (in /dev/shm when it exists: no disk traffic).
inline std::string as_file(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const std::string path = std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + "/agarre_fuzz_" +
                                  std::to_string(getpid()) + extension;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Aborts (a crash libFuzzer keeps) when a reader gives a value and errors, or neither, or an
// empty message.
template <class Errors>
void require_value_xor_errors(bool has_value, const Errors& errors) {
  if (has_value == !errors.empty()) __builtin_trap();
  for (const auto& e : errors)
    if (std::string(e).empty()) __builtin_trap();
}

}  // namespace agarre::fuzz
