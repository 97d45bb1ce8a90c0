#include "test_files.hpp"

namespace agarre::vision::test {

std::string data_file(const std::string& name) { return std::string(VISION_CAMERA_TEST_DATA_DIR) + "/" + name; }

std::string sim_calibration_file() { return VISION_CAMERA_SIM_CALIBRATION; }

std::string scratch_file(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = VISION_CAMERA_SCRATCH_DIR;
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
  return p.string();
}

}  // namespace agarre::vision::test
