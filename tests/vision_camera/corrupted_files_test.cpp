// Every reader on truncated and corrupted versions of the sample files: a model or errors, never
// both, never neither, never a crash.
#include <catch2/catch.hpp>
#include <fstream>
#include <random>
#include <sstream>

#include "agarre/vision/calibration_io_opencv.hpp"
#include "agarre/vision/calibration_io_ros.hpp"
#include "agarre/vision/calibration_io_xml.hpp"
#include "test_files.hpp"

using namespace agarre::vision;
using agarre::vision::test::data_file;
using agarre::vision::test::sim_calibration_file;

namespace {

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

template <class Model>
bool consistent(const CalibrationRead<Model>& r) {
  return r.ok() == r.errors().empty();
}

// Runs every reader on `text`; returns how many gave a consistent answer (all of them, or a bug).
int read_with_every_reader(const std::string& text) {
  int n = 0;
  n += consistent(parse_opencv_camera(text, "x"));
  n += consistent(parse_opencv_stereo_head(text, "x"));
  n += consistent(parse_ros_camera_info(text, "x"));
  n += consistent(parse_ros_stereo_head(text, "l", text, "r"));
  n += consistent(parse_stereo_calibration_xml(text, "x"));
  return n;
}

}  // namespace

TEST_CASE("readers survive truncated and corrupted files", "[io][errors]") {
  const std::vector<std::string> samples = {
      data_file("opencv_camera.yml"), data_file("opencv_camera.xml"), data_file("opencv_camera.json"),
      data_file("opencv_stereo.yml"), data_file("ros_left.yaml"),     data_file("ros_right.yaml"),
      data_file("stereo_head.xml"),   sim_calibration_file(),
  };
  std::mt19937 rng(99);
  for (const auto& path : samples) {
    const std::string original = contents(path);
    REQUIRE(!original.empty());
    for (std::size_t cut = 0; cut < original.size(); cut += 7) {
      INFO(path << " truncated to " << cut << " bytes");
      REQUIRE(read_with_every_reader(original.substr(0, cut)) == 5);
    }
    std::uniform_int_distribution<std::size_t> where(0, original.size() - 1);
    std::uniform_int_distribution<int> byte(0, 255);
    const std::string specials = "[]{}:,<>/\"'-!&%\n";
    std::uniform_int_distribution<std::size_t> special(0, specials.size() - 1);
    for (int i = 0; i < 300; ++i) {
      std::string corrupted = original;
      for (int k = 0; k < 3; ++k) {
        corrupted[where(rng)] = i % 2 ? static_cast<char>(byte(rng)) : specials[special(rng)];
      }
      INFO(path << " corrupted, round " << i);
      REQUIRE(read_with_every_reader(corrupted) == 5);
    }
  }
}
