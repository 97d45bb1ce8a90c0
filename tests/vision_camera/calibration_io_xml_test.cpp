// agarre's own calibration XML, and the calibration of the simulated stereo head.
#include "agarre/vision/calibration_io_xml.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "agarre/vision/projection.hpp"
#include "agarre/vision/reconstruction.hpp"
#include "test_files.hpp"

using namespace agarre::vision;
using agarre::vision::test::data_file;
using agarre::vision::test::scratch_file;
using agarre::vision::test::sim_calibration_file;
using Strings = std::vector<std::string>;

namespace {

const char* kIntrinsics = R"(<intrinsics u0_px="319.5" v0_px="239.5" f_m="0.004" du_m="6e-6" dv_m="6e-6"/>)";
const char* kImage = R"(<image width_px="640" height_px="480"/>)";

// A document with one line per element, so that line numbers are easy to read off.
std::string head_xml(const std::string& left_body, const std::string& right_body,
                     const std::string& head_attributes = R"(baseline_m="0.06")", const std::string& extra = "") {
  return "<?xml version=\"1.0\"?>\n"  // 1
         "<stereo_head " +
         head_attributes +
         ">\n"  // 2
         "  <camera name=\"left\">\n" +
         left_body +  // 3..
         "  </camera>\n"
         "  <camera name=\"right\">\n" +
         right_body + "  </camera>\n" + extra + "</stereo_head>\n";
}

std::string body(const std::string& intrinsics = kIntrinsics, const std::string& image = kImage,
                 const std::string& configuration = "") {
  return "    " + intrinsics + "\n    " + image + "\n" + (configuration.empty() ? "" : "    " + configuration + "\n");
}

Strings errors_of(const std::string& text) { return parse_stereo_calibration_xml(text, "head.xml").errors(); }

}  // namespace

TEST_CASE("the calibration of the simulated stereo head", "[io][xml][sim]") {
  const auto r = read_stereo_calibration_xml(sim_calibration_file());
  CHECK(r.diagnostics.empty());
  REQUIRE(r.ok());
  const StereoCalibration& c = *r.model;
  CHECK(c.name == "simulated stereo head");
  CHECK(c.head.baseline_m == 0.06);
  for (const CameraIntrinsics* cam : {&c.head.left, &c.head.right}) {
    CHECK(cam->width_px == 640);
    CHECK(cam->height_px == 480);
    CHECK(cam->f_m == 0.004);
    CHECK(cam->du_m == 6e-6);
    CHECK(cam->fx_px() == Approx(0.004 / 6e-6));
    CHECK(cam->u0_px == 319.5);
    CHECK(cam->v0_px == 239.5);
  }
  CHECK(c.head.left == c.head.right);
  CHECK_FALSE(c.head.right_from_left);
  REQUIRE(c.has_configuration());
  // The cameras look along the approach axis Z_e: their optical axes are parallel to it.
  for (const auto& config : {*c.left_configuration, *c.right_configuration}) {
    CHECK(config.is_planar());
    CHECK(config.alpha_rad == 0.0);
    const Eigen::Vector3d optical_axis_in_e = config.end_effector_from_camera().rotation() * Eigen::Vector3d::UnitZ();
    CHECK((optical_axis_in_e - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  }
  // The configurations agree with the baseline: ^rT_l = translation by (-b, 0, 0) (eq. 4.5).
  CHECK(c.right_from_left_via_end_effector().is_approx(RigidTransform::translation({-0.06, 0, 0}), 1e-15));
  // A point 0.2 m ahead of the end effector on its approach axis is seen by both cameras.
  const Eigen::Vector3d target_e(0, 0, 0.2);
  const StereoProjection s = project_stereo(c.head, c.left_configuration->to_camera(target_e), CameraSide::left);
  CHECK(s.ok());
  const Reconstruction back = reconstruct(c.head, s.left.pixel, s.right.pixel, CameraSide::left);
  REQUIRE(back.ok());
  CHECK((c.left_configuration->to_end_effector(back.point_m) - target_e).norm() < 1e-12);
}

TEST_CASE("our XML: a head that is not ideal", "[io][xml]") {
  const std::string path = data_file("stereo_head.xml");
  const auto r = read_stereo_calibration_xml(path);
  CHECK(r.errors().empty());
  REQUIRE(r.ok());
  const StereoCalibration& c = *r.model;
  CHECK(c.name == "bench head");
  CHECK(c.head.baseline_m == 0.1);
  CHECK(c.head.left.ku == 1.2);
  CHECK(c.head.left.fx_px() == Approx(720));
  CHECK(c.head.right.kv == 1.0);  // default
  CHECK(c.head.right.u0_px == 310);
  REQUIRE(c.left_configuration);
  CHECK(*c.left_configuration == CameraConfiguration{0.05, 0.04, 0.12, 0.1, 0.02, -0.03});
  CHECK(*c.right_configuration == CameraConfiguration::planar(-0.05, 0.04, 0.12, 0.1));
  REQUIRE(c.head.right_from_left);
  CHECK(c.head.right_from_left->is_approx(RigidTransform::from_rpy({-0.1, 0, 0.001}, {0, 0.002, 0}), 0.0));
  CHECK(r.warnings().empty());
}

TEST_CASE("our XML: write and read back", "[io][xml]") {
  const auto original = read_stereo_calibration_xml(data_file("stereo_head.xml"));
  REQUIRE(original.ok());
  std::string error;
  const std::string path = scratch_file("written_head.xml", "");
  REQUIRE(write_stereo_calibration_xml(*original.model, path, &error));
  const auto back = read_stereo_calibration_xml(path);
  CHECK(back.diagnostics.empty());
  REQUIRE(back.ok());
  const StereoCalibration& a = *original.model;
  const StereoCalibration& b = *back.model;
  CHECK(b.name == a.name);
  CHECK(b.head.left == a.head.left);
  CHECK(b.head.right == a.head.right);
  CHECK(b.head.baseline_m == a.head.baseline_m);
  CHECK(b.left_configuration == a.left_configuration);
  CHECK(b.right_configuration == a.right_configuration);
  REQUIRE(b.head.right_from_left);
  CHECK(b.head.right_from_left->is_approx(*a.head.right_from_left, 1e-15));  // through RPY angles

  StereoCalibration bare = b;
  bare.name = "a <quoted> & \"named\" head";
  bare.left_configuration.reset();
  bare.right_configuration.reset();
  bare.head.right_from_left.reset();
  const auto parsed = parse_stereo_calibration_xml(format_stereo_calibration_xml(bare), "bare.xml");
  REQUIRE(parsed.ok());
  CHECK(parsed.model->name == bare.name);
  CHECK_FALSE(parsed.model->has_configuration());
  CHECK_FALSE(parsed.model->head.right_from_left);

  CHECK_FALSE(write_stereo_calibration_xml(bare, data_file("no_such_folder/x.xml"), &error));
  CHECK(error == data_file("no_such_folder/x.xml") + ": cannot write the file");
}

TEST_CASE("our XML: files that cannot be read", "[io][xml][errors]") {
  const std::string missing = data_file("no_such_head.xml");
  CHECK(read_stereo_calibration_xml(missing).errors() == Strings{missing + ": cannot open file: it does not exist"});
  const std::string empty = scratch_file("empty_head.xml", "\n\n");
  CHECK(read_stereo_calibration_xml(empty).errors() == Strings{empty + ": file is empty"});
  CHECK(errors_of("") == Strings{"head.xml: file is empty"});
  CHECK(errors_of("<stereo_head baseline_m=\"0.06\">\n  <camera name=\"left\">\n</stereo_head>\n") ==
        Strings{"head.xml:2: malformed XML: an element is not closed, or is closed by another element's end tag"});
  CHECK(errors_of("<stereo_head baseline_m=\"0.06\" baseline_m=\"1\"/>") ==
        Strings{"head.xml:1: malformed XML: bad attribute: write each attribute once, as name=\"value\""});
  CHECK(errors_of("<!-- only a comment -->") == Strings{"head.xml:1: no element in the document"});
  CHECK(errors_of("\n\ncalibration: yes\n") == Strings{"head.xml:3: not an XML document: it does not start with '<'"});
  const char garbage[] = "\x00\x01\x02garbage\xff";
  CHECK(errors_of(std::string(garbage, sizeof garbage - 1)) ==
        Strings{"head.xml:1: not an XML document: it does not start with '<'"});
  CHECK(errors_of("<opencv_storage><a>1</a></opencv_storage>") ==
        Strings{"head.xml:1: the root element is <opencv_storage>, expected <stereo_head>"});
  CHECK(errors_of(head_xml(body(), body()) + "<stereo_head/>\n") ==
        Strings{"head.xml:12: a second top-level element <stereo_head>: the file holds one <stereo_head>"});
}

TEST_CASE("our XML: missing, unknown and repeated parts", "[io][xml][errors]") {
  CHECK(parse_stereo_calibration_xml(head_xml(body(), body()), "head.xml").ok());
  CHECK(errors_of(head_xml(body(), body(), "")) ==
        Strings{"head.xml:2: <stereo_head> is missing baseline_m (baseline b_{l,r} in metres)"});
  CHECK(
      errors_of(head_xml(body(), body(), R"(baseline_m="6 cm")")) ==
      Strings{"head.xml:2: <stereo_head> baseline_m is '6 cm', expected a finite number (baseline b_{l,r} in metres)"});
  CHECK(errors_of(head_xml(body(), body(), R"(baseline_m="0.06" version="2")")) ==
        Strings{"head.xml:2: <stereo_head> version is '2'; this reader knows version 1"});
  CHECK(errors_of(head_xml(body(), body(), R"(baseline="0.06" baseline_m="0.06")")) ==
        Strings{"head.xml:2: <stereo_head> has an unknown attribute 'baseline'; expected version, name, baseline_m"});
  CHECK(errors_of(
            head_xml(body(R"(<intrinsics u0_px="319.5" v0_px="239.5" f="0.004" du_m="6e-6" dv_m="6e-6"/>)"), body())) ==
        Strings{"head.xml:4: <intrinsics> has an unknown attribute 'f'; expected u0_px, v0_px, f_m, ku, kv, du_m, dv_m",
                "head.xml:4: <intrinsics> is missing f_m (focal length f in metres)"});
  CHECK(errors_of(head_xml("    " + std::string(kImage) + "\n", body())) ==
        Strings{"head.xml:3: <camera name=\"left\"> has no <intrinsics>"});
  CHECK(errors_of(head_xml(body() + "    " + kImage + "\n", body())) ==
        Strings{"head.xml:6: a second <image> in <camera name=\"left\">; there must be one"});
  CHECK(errors_of(head_xml(body() + "    <lens/>\n", body())) ==
        Strings{"head.xml:6: unknown element <lens> in <camera name=\"left\">; expected <intrinsics>, <image>, "
                "<configuration>"});
  CHECK(errors_of(head_xml(body(), body(), R"(baseline_m="0.06")", "  <baseline>0.06</baseline>\n")) ==
        Strings{"head.xml:11: unknown element <baseline> in <stereo_head>; expected <camera>, <right_from_left>"});
  const std::string two_lefts = "<stereo_head baseline_m=\"0.06\">\n  <camera name=\"left\">\n" + body() +
                                "  </camera>\n  <camera name=\"left\">\n" + body() + "  </camera>\n</stereo_head>\n";
  CHECK(errors_of(two_lefts) == Strings{"head.xml:6: a second <camera name=\"left\">; there must be one",
                                        "head.xml:1: no <camera name=\"right\">"});
  const std::string centre =
      "<stereo_head baseline_m=\"0.06\">\n  <camera name=\"centre\"/>\n  <camera/>\n</stereo_head>";
  CHECK(errors_of(centre) == Strings{"head.xml:2: <camera> name is 'centre', expected 'left' or 'right'",
                                     "head.xml:3: <camera> is missing name ('left' or 'right')",
                                     "head.xml:1: no <camera name=\"left\">",
                                     "head.xml:1: no <camera name=\"right\">"});
}

TEST_CASE("our XML: wrong values", "[io][xml][errors]") {
  CHECK(errors_of(
            head_xml(body(R"(<intrinsics u0_px="319.5" v0_px="239.5" f_m="0" du_m="6e-6" dv_m="-6e-6"/>)"), body())) ==
        Strings{"head.xml:4: left camera: f_m must be positive and finite, got 0",
                "head.xml:4: left camera: dv_m must be positive and finite, got -6e-06"});
  CHECK(errors_of(
            head_xml(body(R"(<intrinsics u0_px="nan" v0_px="239.5" f_m="0.004" du_m="6e-6" dv_m="6e-6"/>)"), body())) ==
        Strings{"head.xml:4: <intrinsics> u0_px is 'nan', expected a finite number (principal point u0 in pixels)"});
  CHECK(errors_of(head_xml(body(kIntrinsics, R"(<image width_px="640.5" height_px="0"/>)"), body())) ==
        Strings{"head.xml:5: <image> width_px is '640.5', expected a positive whole number (image width dim_u in "
                "pixels)",
                "head.xml:5: <image> height_px is '0', expected a positive whole number (image height dim_v in "
                "pixels)"});
  CHECK(errors_of(head_xml(body(), body(kIntrinsics, R"(<image width_px="800" height_px="600"/>)"))) ==
        Strings{"head.xml:9: left and right image sizes differ (640x480 vs 800x600)"});
  CHECK(errors_of(head_xml(body(), body(), R"(baseline_m="-0.06")")) ==
        Strings{"head.xml:2: baseline_m must be positive and finite, got -0.06"});
  CHECK(errors_of(head_xml(body(), body(), R"(baseline_m="0.06")",
                           "  <right_from_left tx_m=\"0.06\" ty_m=\"0\" tz_m=\"0\"/>\n")) ==
        Strings{"head.xml:11: right_from_left puts the right camera at x = -0.06 m in the left camera's frame; it must "
                "be on the +X side (eq. 4.5: ^rt_l = (-b, 0, 0)): are left and right swapped?"});
  CHECK(
      errors_of(head_xml(body(), body(), R"(baseline_m="0.06")", "  <right_from_left tx_m=\"-0.06\" ty_m=\"0\"/>\n")) ==
      Strings{"head.xml:11: <right_from_left> is missing tz_m (translation t_z in metres)"});
}

TEST_CASE("our XML: configurations", "[io][xml][errors]") {
  const std::string config = R"(<configuration tx_m="0.03" ty_m="0.05" tz_m="0.1" alpha_rad="0"/>)";
  CHECK(errors_of(head_xml(body(kIntrinsics, kImage, config), body())) ==
        Strings{"head.xml:8: only the left camera has a <configuration>; give both cameras one, or neither"});
  CHECK(errors_of(head_xml(body(kIntrinsics, kImage, R"(<configuration tx_m="0.03" ty_m="0.05" tz_m="0.1"/>)"),
                           body(kIntrinsics, kImage, config))) ==
        Strings{"head.xml:6: <configuration> is missing alpha_rad (rotation alpha about Z in radians)"});
  CHECK(
      errors_of(head_xml(body(kIntrinsics, kImage, R"(<configuration tx_m="0.03" ty_m="0.05" tz_m="0.1" alpha="0"/>)"),
                         body(kIntrinsics, kImage, config))) ==
      Strings{"head.xml:6: <configuration> has an unknown attribute 'alpha'; expected tx_m, ty_m, tz_m, alpha_rad, "
              "beta_rad, gamma_rad",
              "head.xml:6: <configuration> is missing alpha_rad (rotation alpha about Z in radians)"});
}

TEST_CASE("our XML: warnings", "[io][xml]") {
  const auto r = parse_stereo_calibration_xml(
      head_xml(body(R"(<intrinsics u0_px="700" v0_px="239.5" f_m="0.004" du_m="6e-6" dv_m="6e-6"/>)"),
               body(R"(<intrinsics u0_px="319.5" v0_px="239.5" f_m="0.0042" du_m="6e-6" dv_m="6e-6"/>)")),
      "head.xml");
  REQUIRE(r.ok());
  CHECK(r.warnings() ==
        Strings{"head.xml:4: warning: left camera principal point (700, 239.5) px lies outside the 640x480 "
                "image",
                "head.xml:2: warning: left and right focal lengths differ by 4.8% (fx 666.7 vs 700.0 px, fy "
                "666.7 vs 700.0 px): reconstruction (eq. 4.6) assumes identical cameras"});
}
