// Reading ROS camera_info YAML files.
#include "agarre/vision/calibration_io_ros.hpp"

#include <catch2/catch.hpp>

#include "test_files.hpp"

using namespace agarre::vision;
using agarre::vision::test::data_file;
using agarre::vision::test::scratch_file;
using Strings = std::vector<std::string>;

namespace {

std::string camera_info(const std::string& camera_matrix_data, const std::string& projection_data, int width = 640) {
  return "image_width: " + std::to_string(width) +
         "\nimage_height: 480\ncamera_name: cam\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [" + camera_matrix_data +
         "]\ndistortion_model: plumb_bob\nprojection_matrix:\n  rows: 3\n  cols: 4\n  data: [" + projection_data +
         "]\n";
}

const std::string kK = "600, 0, 320, 0, 600, 240, 0, 0, 1";
const std::string kLeftP = "600, 0, 320, 0, 0, 600, 240, 0, 0, 0, 1, 0";
const std::string kRightP = "600, 0, 320, -36, 0, 600, 240, 0, 0, 0, 1, 0";  // b = 36 / 600 = 0.06 m

Strings errors_of(const std::string& text) { return parse_ros_camera_info(text, "left.yaml").errors(); }

}  // namespace

TEST_CASE("ROS camera_info file", "[io][ros]") {
  const std::string path = data_file("ros_left.yaml");
  const auto r = read_ros_camera_info(path);
  CHECK(r.errors().empty());
  REQUIRE(r.ok());
  const RosCameraInfo& info = *r.model;
  CHECK(info.camera_name == "narrow_stereo/left");
  CHECK(info.distortion_model == "plumb_bob");
  CHECK(info.intrinsics.width_px == 640);
  CHECK(info.intrinsics.height_px == 480);
  CHECK(info.intrinsics.fx_px() == Approx(645.5));
  CHECK(info.intrinsics.fy_px() == Approx(644.0));
  CHECK(info.intrinsics.u0_px == 322.25);
  CHECK(info.intrinsics.v0_px == 238.75);
  REQUIRE(info.projection);
  CHECK((*info.projection)(0, 0) == 640.0);
  REQUIRE(info.rectification);
  CHECK((*info.rectification)(0, 2) == -0.01);
  CHECK(r.warnings() ==
        Strings{path + ": warning: non-zero distortion coefficients in distortion_coefficients are ignored: the model "
                       "assumes narrow-angle lenses",
                path + ": warning: rectification_matrix is not the identity: the model assumes parallel optical "
                       "axes; for a stereo pair, use rectified images and read the intrinsics from projection_matrix"});
}

TEST_CASE("ROS stereo pair: baseline = -P[0][3] / P[0][0] of the right camera", "[io][ros]") {
  const std::string left = data_file("ros_left.yaml"), right = data_file("ros_right.yaml");
  const auto r = read_ros_stereo_head(left, right);
  CHECK(r.errors().empty());
  REQUIRE(r.ok());
  CHECK(r.model->baseline_m == Approx(0.06));  // 38.4 / 640
  CHECK(r.model->left.fx_px() == Approx(645.5));
  CHECK(r.model->right.fx_px() == Approx(643.5));
  CHECK_FALSE(r.model->right_from_left);
  CHECK(r.warnings().size() == 4);  // distortion and rectification, in each file

  // The rectified cameras: intrinsics from P, which are identical, and no rectification warning.
  CalibrationReadOptions rectified;
  rectified.ros_intrinsics = RosIntrinsicsSource::projection_matrix;
  const auto p = read_ros_stereo_head(left, right, rectified);
  REQUIRE(p.ok());
  CHECK(p.model->left == p.model->right);
  CHECK(p.model->left.fx_px() == Approx(640));
  CHECK(p.model->left.u0_px == 320);
  CHECK(p.model->baseline_m == Approx(0.06));
  CHECK(p.warnings() == Strings{left + ": warning: non-zero distortion coefficients in distortion_coefficients are "
                                       "ignored: the model assumes narrow-angle lenses",
                                right + ": warning: non-zero distortion coefficients in distortion_coefficients are "
                                        "ignored: the model assumes narrow-angle lenses"});
}

TEST_CASE("ROS stereo pair: inconsistent files", "[io][ros][errors]") {
  const std::string left = camera_info(kK, kLeftP), right = camera_info(kK, kRightP);
  CHECK(parse_ros_stereo_head(left, "left.yaml", right, "right.yaml").ok());
  CHECK(parse_ros_stereo_head(left, "left.yaml", camera_info(kK, kRightP, 800), "right.yaml").errors() ==
        Strings{"right.yaml: left and right image sizes differ (640x480 vs 800x480)"});
  // Swapped files: the "right" one has P[0][3] = 0, the "left" one does not.
  const auto swapped = parse_ros_stereo_head(right, "right.yaml", left, "left.yaml");
  CHECK(swapped.errors() == Strings{"left.yaml: projection_matrix gives a baseline -P[0][3] / P[0][0] of 0 m, expected "
                                    "a positive length: is this the right camera's file?"});
  CHECK(swapped.warnings() == Strings{"right.yaml: warning: projection_matrix P[0][3] is -36, expected 0 for the left "
                                      "camera of a stereo pair: are left and right swapped?"});
  const std::string no_p =
      "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [" + kK + "]}\n";
  CHECK(parse_ros_stereo_head(left, "left.yaml", no_p, "right.yaml").errors() ==
        Strings{"right.yaml: projection_matrix is missing: the baseline of a ROS stereo pair is -P[0][3] / P[0][0] of "
                "the right camera"});
  CHECK(parse_ros_stereo_head(left, "left.yaml", camera_info(kK, "0, 0, 320, -36, 0, 600, 240, 0, 0, 0, 1, 0"),
                              "right.yaml")
            .errors() == Strings{"right.yaml: projection_matrix P[0][0] must be positive, got 0"});
  CHECK(parse_ros_stereo_head(left, "left.yaml", camera_info(kK, "600, 0, 320, -36000, 0, 600, 240, 0, 0, 0, 1, 0"),
                              "right.yaml")
            .warnings() == Strings{"right.yaml: warning: baseline -P[0][3] / P[0][0] = 60 m is implausible for a "
                                   "stereo head"});
  // Errors in both files are all reported.
  CHECK(parse_ros_stereo_head("", "left.yaml", "image_width: 640\n", "right.yaml").errors() ==
        Strings{"left.yaml: file is empty", "right.yaml: image_height is missing",
                "right.yaml: camera_matrix is missing"});
}

TEST_CASE("ROS reader: files that cannot be read", "[io][ros][errors]") {
  const std::string missing = data_file("no_such_left.yaml");
  const std::string empty = scratch_file("ros_empty.yaml", "");
  CHECK(read_ros_camera_info(missing).errors() == Strings{missing + ": cannot open file: it does not exist"});
  CHECK(read_ros_camera_info(empty).errors() == Strings{empty + ": file is empty"});
  CHECK(read_ros_stereo_head(missing, empty).errors() ==
        Strings{missing + ": cannot open file: it does not exist", empty + ": file is empty"});
  const std::string garbage = scratch_file("ros_garbage.yaml", "camera_matrix: {rows: 3, cols: 3, data: [1, 2\n");
  CHECK(read_ros_camera_info(garbage).errors() ==
        Strings{garbage + ":1: syntax error: did not find expected ',' or ']' (while parsing a flow sequence)"});
}

TEST_CASE("ROS reader: missing and mistyped fields", "[io][ros][errors]") {
  CHECK(errors_of("camera_name: cam\n") == Strings{"left.yaml: image_width is missing",
                                                   "left.yaml: image_height is missing",
                                                   "left.yaml: camera_matrix is missing"});
  CHECK(errors_of("image_width: 640\nimage_height: 480\ncamera_matrix:\n  rows: 3\n  cols: 3\n  data: [600, 0, 320, 0, "
                  "600, 240, 0, 0]\n") == Strings{"left.yaml: camera_matrix has 8 values, expected 9"});
  CHECK(errors_of("image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [" + kK +
                  "]}\ncamera_name: [a, b]\n") == Strings{"left.yaml: camera_name is a list, expected text"});
  CHECK(errors_of("image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [" + kK +
                  "]}\ndistortion_model: 5\n") == Strings{"left.yaml: distortion_model is 5, expected text"});
  CHECK(errors_of("image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [" + kK +
                  "]}\nprojection_matrix: {rows: 3, cols: 3, data: [" + kK + "]}\n") ==
        Strings{"left.yaml: projection_matrix is 3x3, expected 3x4"});
  CHECK(errors_of("image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [" + kK +
                  "]}\nrectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, true]}\n") ==
        Strings{"left.yaml: rectification_matrix value 9 is 'true', expected a number"});
  CalibrationReadOptions rectified;
  rectified.ros_intrinsics = RosIntrinsicsSource::projection_matrix;
  CHECK(parse_ros_camera_info(
            "image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: [" + kK + "]}\n", "left.yaml",
            rectified)
            .errors() ==
        Strings{"left.yaml: projection_matrix is missing; it is needed to read the rectified camera (ros_intrinsics)"});
}
