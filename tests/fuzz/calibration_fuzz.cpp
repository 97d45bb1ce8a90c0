// libFuzzer target for calibration files: agarre's XML, OpenCV FileStorage (YAML or XML) and
// ROS camera_info YAML; the first byte chooses the reader. A calibration or messages, never
// a crash.
#include "agarre/vision/calibration_io_opencv.hpp"
#include "agarre/vision/calibration_io_ros.hpp"
#include "agarre/vision/calibration_io_xml.hpp"

namespace {
template <class Read>
void check(const Read& r) {
  const bool value = r.model.has_value();
  bool error = false;
  for (const auto& d : r.diagnostics) {
    if (d.message.empty()) __builtin_trap();
    error = error || d.severity == agarre::vision::Severity::error;
  }
  if (value == error) __builtin_trap();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 3) {
    case 0: check(agarre::vision::parse_stereo_calibration_xml(text, "fuzz.xml")); break;
    case 1: check(agarre::vision::parse_opencv_stereo_head(text, "fuzz.yml")); break;
    default: check(agarre::vision::parse_ros_camera_info(text, "fuzz.yaml")); break;
  }
  return 0;
}
