// Reading OpenCV FileStorage calibration files.
#include "agarre/vision/calibration_io_opencv.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

#include "test_files.hpp"

using namespace agarre::vision;
using agarre::vision::test::data_file;
using agarre::vision::test::scratch_file;
using Strings = std::vector<std::string>;

namespace {

// An OpenCV camera file around the given camera_matrix entry.
std::string camera_yaml(const std::string& camera_matrix) {
  return "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: " + camera_matrix + "\n";
}

std::string matrix(int rows, int cols, const std::string& data) {
  return "!!opencv-matrix\n   rows: " + std::to_string(rows) + "\n   cols: " + std::to_string(cols) +
         "\n   dt: d\n   data: [ " + data + " ]";
}

Strings errors_of(const std::string& text) { return parse_opencv_camera(text, "calib.yaml").errors(); }

}  // namespace

TEST_CASE("OpenCV YAML camera file", "[io][opencv]") {
  const std::string path = data_file("opencv_camera.yml");
  const auto r = read_opencv_camera(path);
  CHECK(r.errors().empty());
  REQUIRE(r.ok());
  const CameraIntrinsics& c = *r.model;
  CHECK(c.width_px == 640);
  CHECK(c.height_px == 480);
  CHECK(c.u0_px == 318.25);
  CHECK(c.v0_px == 241.75);
  CHECK(c.fx_px() == Approx(652.5));
  CHECK(c.fy_px() == Approx(650.0));
  CHECK(c.du_m == PixelPitch::nominal().du_m);
  CHECK(r.warnings() == Strings{path + ": warning: non-zero distortion coefficients in distortion_coefficients are "
                                       "ignored: the model assumes narrow-angle lenses"});
}

TEST_CASE("OpenCV XML camera file, with the sensor's pixel pitch", "[io][opencv]") {
  CalibrationReadOptions options;
  options.pixel_pitch = {4.4e-6, 4.4e-6};
  const auto r = read_opencv_camera(data_file("opencv_camera.xml"), options);
  REQUIRE(r.ok());
  CHECK(r.diagnostics.empty());  // zero distortion: nothing to warn about
  CHECK(r.model->width_px == 1280);
  CHECK(r.model->height_px == 960);
  CHECK(r.model->u0_px == 639.5);
  CHECK(r.model->fx_px() == Approx(1100));
  CHECK(r.model->f_m == Approx(1100 * 4.4e-6));
  CHECK(r.model->ku == Approx(1.0));
}

TEST_CASE("OpenCV JSON camera file", "[io][opencv]") {
  const auto r = read_opencv_camera(data_file("opencv_camera.json"));
  CHECK(r.diagnostics.empty());
  REQUIRE(r.ok());
  CHECK(r.model->fx_px() == Approx(650));
  CHECK(r.model->u0_px == 320);
  CHECK(r.model->v0_px == 240);
  CHECK(r.model->width_px == 640);
}

TEST_CASE("OpenCV stereo file: baseline from T", "[io][opencv]") {
  const std::string path = data_file("opencv_stereo.yml");
  CalibrationReadOptions options;
  options.length_unit_m = 0.001;  // T in millimetres
  const auto r = read_opencv_stereo_head(path, options);
  CHECK(r.diagnostics.empty());
  REQUIRE(r.ok());
  const StereoHead& h = *r.model;
  CHECK(h.baseline_m == Approx(0.06));
  CHECK(h.left.u0_px == 320);
  CHECK(h.right.u0_px == 316);
  CHECK(h.right.v0_px == 242);
  CHECK(h.left.fx_px() == Approx(640));
  REQUIRE(h.right_from_left);
  CHECK(h.right_from_left->translation_m().isApprox(Eigen::Vector3d(-0.06, 0, 0)));
  CHECK(h.right_from_left->rpy().beta_rad == Approx(0.0035));

  // Read as metres, the same T is a 60 m baseline.
  const auto as_metres = read_opencv_stereo_head(path);
  REQUIRE(as_metres.ok());
  CHECK(as_metres.model->baseline_m == Approx(60));
  CHECK(as_metres.warnings() == Strings{path + ": warning: baseline |T| = 60 m is implausible for a stereo head: if "
                                               "T is in millimetres, set length_unit_m to 0.001"});
}

TEST_CASE("OpenCV stereo calibration in two files", "[io][opencv]") {
  const std::string intrinsics = data_file("opencv_stereo_intrinsics.yml");
  const auto r = read_opencv_stereo_head(intrinsics, data_file("opencv_stereo_extrinsics.yml"));
  CHECK(r.errors().empty());
  REQUIRE(r.ok());
  CHECK(r.model->baseline_m == Approx(0.12));
  CHECK(r.model->left.width_px == 800);
  CHECK(r.model->right.height_px == 600);
  CHECK(r.warnings() == Strings{intrinsics + ": warning: non-zero distortion coefficients in D1 are ignored: the "
                                             "model assumes narrow-angle lenses"});
  // The extrinsics alone are not a stereo head.
  const std::string extrinsics = data_file("opencv_stereo_extrinsics.yml");
  CHECK(read_opencv_stereo_head(extrinsics).errors() ==
        Strings{extrinsics + ": M1 is missing", extrinsics + ": M2 is missing", extrinsics + ": image_width is missing",
                extrinsics + ": image_height is missing"});
}

TEST_CASE("OpenCV reader: files that cannot be read", "[io][opencv][errors]") {
  const std::string missing = data_file("no_such_file.yml");
  CHECK(read_opencv_camera(missing).errors() == Strings{missing + ": cannot open file: it does not exist"});
  const std::string folder = data_file("");
  CHECK(read_opencv_camera(folder).errors() == Strings{folder + ": cannot read file: not a regular file"});
  const std::string empty = scratch_file("opencv_empty.yml", "");
  CHECK(read_opencv_camera(empty).errors() == Strings{empty + ": file is empty"});
  CHECK(read_opencv_stereo_head(empty).errors() == Strings{empty + ": file is empty"});
  CHECK(errors_of(" \n\t\n") == Strings{"calib.yaml: file is empty"});
}

TEST_CASE("OpenCV reader: malformed documents", "[io][opencv][errors]") {
  CHECK(errors_of("%YAML:1.0\ncamera_matrix: [1, 2\n") ==
        Strings{"calib.yaml:2: syntax error: did not find expected ',' or ']' (while parsing a flow sequence)"});
  CHECK(errors_of("%YAML:1.0\n- 1\n- 2\n") ==
        Strings{"calib.yaml: the top level is a list, expected a map of named fields"});
  CHECK(errors_of("<?xml version=\"1.0\"?>\n<opencv_storage>\n<image_width>640</image_width>\n") ==
        Strings{"calib.yaml:2: malformed XML: an element is not closed, or a '<' is out of place"});
  // OpenCV 4.6's own XML parser crashes on this one (opencv/opencv#25946).
  CHECK(errors_of("<?xml version=") == Strings{"calib.yaml:1: malformed XML: bad <?...?> declaration"});
  CHECK(errors_of("just some words") ==
        Strings{"calib.yaml:1: syntax error: Only collections as YAML streams are supported by this parser"});
  const char elf[] =
      "\x7f"
      "ELF\x02\x01\x01\0\0\0\xff\xfe";
  const std::string binary(elf, sizeof elf - 1);
  CHECK_FALSE(parse_opencv_camera(binary, "calib.yaml").ok());
  CHECK(parse_opencv_camera(binary, "calib.yaml").errors().size() == 1);
  // OpenCV 4.6's YAML parser never returns on these (found by the calibration fuzz target).
  CHECK(errors_of("%YAML:1.0\n----/\nR\nM\n") ==
        Strings{"calib.yaml:2: syntax error: '----/' is not a YAML document marker ('---' alone or followed by a space)"});
  CHECK(errors_of("----x\na\nb\n") ==
        Strings{"calib.yaml:1: syntax error: '----x' is not a YAML document marker ('---' alone or followed by a space)"});
}

TEST_CASE("OpenCV reader: missing and mistyped fields", "[io][opencv][errors]") {
  CHECK(errors_of("%YAML:1.0\nimage_width: 640\n") ==
        Strings{"calib.yaml: camera_matrix is missing", "calib.yaml: image_height is missing"});
  CHECK(errors_of(camera_yaml("abc")) ==
        Strings{"calib.yaml: camera_matrix is 'abc', expected a matrix (a map with rows, cols and data)"});
  CHECK(errors_of(camera_yaml(matrix(3, 3, "600, 0, 320, 0, 600, 240, 0, 0"))) ==
        Strings{"calib.yaml: camera_matrix has 8 values, expected 9"});
  CHECK(errors_of(camera_yaml(matrix(4, 3, "600, 0, 320, 0, 600, 240, 0, 0, 1, 0, 0, 0"))) ==
        Strings{"calib.yaml: camera_matrix is 4x3, expected 3x3"});
  CHECK(errors_of(camera_yaml(matrix(3, 3, "600, 0, 320, 0, x, 240, 0, 0, 1"))) ==
        Strings{"calib.yaml: camera_matrix value 5 is 'x', expected a number"});
  CHECK(errors_of(camera_yaml("{ rows: 3, cols: 3 }")) == Strings{"calib.yaml: camera_matrix has no data"});
  CHECK(errors_of(camera_yaml("{ cols: 3, data: [1] }")) == Strings{"calib.yaml: camera_matrix has no rows"});
  CHECK(errors_of(camera_yaml("{ rows: three, cols: 3, data: [1] }")) ==
        Strings{"calib.yaml: camera_matrix rows is 'three', expected a whole number"});
  CHECK(errors_of(camera_yaml("{ rows: 3, cols: 3, data: 7 }")) ==
        Strings{"calib.yaml: camera_matrix has 1 values, expected 9"});
  CHECK(errors_of(camera_yaml("{ rows: 3, cols: 3, data: { a: 1 } }")) ==
        Strings{"calib.yaml: camera_matrix data is a map, expected a list of numbers"});
  const std::string k = matrix(3, 3, "600, 0, 320, 0, 600, 240, 0, 0, 1");
  CHECK(errors_of("%YAML:1.0\nimage_width: abc\nimage_height: 480\ncamera_matrix: " + k + "\n") ==
        Strings{"calib.yaml: image_width is 'abc', expected a positive whole number"});
  CHECK(errors_of("%YAML:1.0\nimage_width: 640.5\nimage_height: -480\ncamera_matrix: " + k + "\n") ==
        Strings{"calib.yaml: image_width is 640.5, expected a positive whole number",
                "calib.yaml: image_height is -480, expected a positive whole number"});
  CHECK(errors_of("%YAML:1.0\nimage_width: 640\nimage_height: [480]\ncamera_matrix: " + k + "\n") ==
        Strings{"calib.yaml: image_height is a list, expected a positive whole number"});
  CHECK(errors_of(camera_yaml(k) + "distortion_coefficients: " + matrix(1, 5, "0.1, 0, 0, 0") + "\n") ==
        Strings{"calib.yaml: distortion_coefficients has 4 values, expected 5 (1x5)"});
  // A flat list works as a matrix too, and YAML without the directive is accepted.
  const auto flat = parse_opencv_camera(
      "image_width: 640\nimage_height: 480\ncamera_matrix: [600, 0, 320, 0, 600, 240, 0, 0, 1]\n", "calib.yaml");
  CHECK(flat.ok());
}

TEST_CASE("OpenCV reader: inconsistent camera matrices", "[io][opencv][errors]") {
  CHECK(errors_of(camera_yaml(matrix(3, 3, "600, 0, 320, 0, 600, 240, 0, 0, 2"))) ==
        Strings{"calib.yaml: camera_matrix last row is (0 0 2), expected (0 0 1)"});
  CHECK(errors_of(camera_yaml(matrix(3, 3, "-600, 0, 320, 0, 600, 240, 0, 0, 1"))) ==
        Strings{"calib.yaml: camera_matrix fx (K[0][0]) must be positive, got -600"});
  const auto off = parse_opencv_camera(camera_yaml(matrix(3, 3, "600, 0, 900, 0, 600, 240, 0, 0, 1")), "calib.yaml");
  REQUIRE(off.ok());
  CHECK(off.warnings() ==
        Strings{"calib.yaml: warning: camera_matrix principal point (900, 240) px lies outside the 640x480 image"});
}

namespace {

std::string stereo_yaml(const std::string& r, const std::string& t) {
  const std::string k = matrix(3, 3, "600, 0, 320, 0, 600, 240, 0, 0, 1");
  return "%YAML:1.0\nimage_width: 640\nimage_height: 480\nM1: " + k + "\nM2: " + k + "\nR: " + r + "\nT: " + t + "\n";
}

Strings stereo_errors(const std::string& text) { return parse_opencv_stereo_head(text, "stereo.yml").errors(); }

const std::string kIdentity = "[1, 0, 0, 0, 1, 0, 0, 0, 1]";

}  // namespace

TEST_CASE("OpenCV stereo reader: inconsistent extrinsics", "[io][opencv][errors]") {
  CHECK(parse_opencv_stereo_head(stereo_yaml(kIdentity, "[-0.06, 0, 0]"), "stereo.yml").ok());
  CHECK(stereo_errors(stereo_yaml(kIdentity, "[-0.06, 0]")) == Strings{"stereo.yml: T has 2 values, expected 3"});
  CHECK(stereo_errors(stereo_yaml("[1, 0, 0, 0, 1, 0, 0, 0.5, 1]", "[-0.06, 0, 0]")) ==
        Strings{"stereo.yml: R is not a rotation matrix: it is not orthonormal (|R^t R - I| = 0.5)"});
  CHECK(stereo_errors(stereo_yaml("[-1, 0, 0, 0, 1, 0, 0, 0, 1]", "[-0.06, 0, 0]")) ==
        Strings{"stereo.yml: R is not a rotation matrix: it is a reflection (determinant -1)"});
  CHECK(stereo_errors(stereo_yaml(kIdentity, "[0.06, 0, 0]")) ==
        Strings{"stereo.yml: T = (0.06, 0, 0) puts the right camera on the left of the left one; stereoCalibrate "
                "gives T = (-b, 0, 0) for a head whose second camera is on the right: are M1 and M2 swapped?"});
  CHECK(stereo_errors("%YAML:1.0\nimage_width: 640\nimage_height: 480\n") ==
        Strings{"stereo.yml: M1 is missing", "stereo.yml: M2 is missing", "stereo.yml: R is missing",
                "stereo.yml: T is missing"});
  const auto tilted = parse_opencv_stereo_head(stereo_yaml(kIdentity, "[-0.06, 0.006, 0]"), "stereo.yml");
  REQUIRE(tilted.ok());
  CHECK(tilted.warnings() == Strings{"stereo.yml: warning: right_from_left offsets the right camera 5.71 deg off the X "
                                     "axis: the model assumes a horizontal baseline (eq. 4.4)"});
}
