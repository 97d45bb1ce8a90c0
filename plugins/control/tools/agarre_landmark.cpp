// agarre-landmark: the off-line landmark procedure (thesis §6.4.5, algorithm 6.1) as a command.
// From a left and a right image of a rectangular template placed where the grasped object must
// end up (between the fingers, against the border the fingers appear next to), the side of the
// template closest to that border, in both images: the landmark segment, written to the landmark
// file that control.target_generator reads (parameter 'landmark').
//
//   agarre-landmark --left L.png --right R.png --border bottom [--calibration head.xml] -o landmark.xml
//
// Exit codes: 0 the file was written; 1 the landmark could not be learnt from the images (no
// template, four corners not found, ...) or the file could not be written; 2 a bad command line,
// or an image or calibration file that cannot be read.
// `agarre landmark ...` runs this program.
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include <CLI/CLI.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>

#include "agarre/vision/read_image.hpp"
#include "agarre/control/calibration_choice.hpp"
#include "agarre/control/image_border.hpp"
#include "agarre/control/landmark_file.hpp"
#include "agarre/control/landmark_procedure.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;

// An 8-bit grey image, or empty with `error` set.
cv::Mat read_image(const std::string& file, const char* option, std::string& error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    error = std::string(option) + " '" + file + "': no such file";
    return {};
  }
  auto read = agarre::vision::read_image(file, cv::IMREAD_GRAYSCALE);
  if (!read.error.empty()) error = std::string(option) + " " + read.error;
  return read.pixels;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "agarre-landmark: learn the landmark segment from a stereo pair of a rectangular template "
      "(thesis §6.4.5, algorithm 6.1) and write the landmark file for control.target_generator"};
  std::string left_file, right_file, border_name, calibration_file, output_file;
  app.add_option("--left", left_file, "Image of the template from the left camera")->required();
  app.add_option("--right", right_file, "Image of the template from the right camera")->required();
  app.add_option("--border", border_name,
                 "The image border the gripper's fingers are next to: the template's side "
                 "closest to it is the landmark segment")
      ->required()
      ->check(CLI::IsMember({"bottom", "top", "left", "right"}));
  app.add_option("--calibration", calibration_file,
                 "Stereo head calibration (agarre stereo XML); default: the simulated head (sim_stereo_head.xml)");
  app.add_option("-o,--output", output_file, "The landmark file to write")->required();
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);  // our messages name the files
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitUsage;
  }

  const agarre::control::CalibrationChoice choice = agarre::control::choose_calibration(calibration_file, false);
  if (!choice.calibration) {
    std::fprintf(stderr, "agarre-landmark: --calibration: %s\n", choice.error.c_str());
    return kExitUsage;
  }
  std::string error;
  const cv::Mat left = read_image(left_file, "--left", error);
  const cv::Mat right = left.empty() ? cv::Mat() : read_image(right_file, "--right", error);
  if (left.empty() || right.empty()) {
    std::fprintf(stderr, "agarre-landmark: %s\n", error.c_str());
    return kExitUsage;
  }
  const auto border = agarre::control::parse_image_border(border_name);  // checked by CLI11
  const agarre::control::LandmarkProcedureResult result =
      agarre::control::learn_landmark(left, right, choice.calibration->head, *border);
  if (!result.landmark || !result.segment) {
    std::fprintf(stderr, "agarre-landmark: no landmark learnt from --left '%s' and --right '%s': %s\n",
                 left_file.c_str(), right_file.c_str(), result.error.c_str());
    return kExitFailed;
  }
  if (!agarre::control::write_landmark_file(*result.landmark, output_file, &error)) {
    std::fprintf(stderr, "agarre-landmark: -o '%s': %s\n", output_file.c_str(), error.c_str());
    return kExitFailed;
  }
  const agarre::control::LandmarkImage& l = *result.landmark;
  const agarre::control::LandmarkSegment& s = *result.segment;
  std::printf("landmark (fingers at the %s border) written to %s\n", border_name.c_str(), output_file.c_str());
  std::printf("  left image:  (%.2f, %.2f) to (%.2f, %.2f) px\n", l.left[0].u_px, l.left[0].v_px, l.left[1].u_px,
              l.left[1].v_px);
  std::printf("  right image: (%.2f, %.2f) to (%.2f, %.2f) px\n", l.right[0].u_px, l.right[0].v_px, l.right[1].u_px,
              l.right[1].v_px);
  std::printf(
      "  segment: %.1f mm long, %.1f mm from the left camera, centre (%.1f, %.1f, %.1f) mm (left camera frame)\n",
      s.length_m * 1000.0, s.depth_m() * 1000.0, s.centre_m.x() * 1000.0, s.centre_m.y() * 1000.0,
      s.centre_m.z() * 1000.0);
  return kExitOk;
}
