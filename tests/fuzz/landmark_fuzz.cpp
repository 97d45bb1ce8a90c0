// libFuzzer target for landmark files (plugins/control/target, landmark_file.hpp): a landmark
// or errors naming the line, never a crash; what is read back from a good one is written and
// read again to the same values.
#include "agarre/control/landmark_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto read = agarre::control::parse_landmark(text, "fuzz-landmark.xml");
  agarre::fuzz::require_value_xor_errors(read.landmark.has_value(), read.errors);
  if (read.landmark) {
    const auto again = agarre::control::parse_landmark(agarre::control::format_landmark(*read.landmark), "again.xml");
    if (!again.landmark || agarre::control::format_landmark(*again.landmark) != agarre::control::format_landmark(*read.landmark))
      __builtin_trap();
  }
  return 0;
}
