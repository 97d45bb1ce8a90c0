// The model of camera configuration (§4.1.2): ^cT_e and points between camera and end-effector frames.
#include "agarre/vision/camera_configuration.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "agarre/vision/stereo_calibration.hpp"

using namespace agarre::vision;

namespace {

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-12) {
  return (a - b).cwiseAbs().maxCoeff() <= tol;
}

}  // namespace

TEST_CASE("the planar configuration is the matrix of eq. 4.19", "[configuration]") {
  const double a = 0.3;
  const CameraConfiguration c = CameraConfiguration::planar(0.01, 0.02, 0.03, a);
  CHECK(c.is_planar());
  Eigen::Matrix4d expected;
  expected << std::cos(a), -std::sin(a), 0, 0.01,  //
      std::sin(a), std::cos(a), 0, 0.02,           //
      0, 0, 1, 0.03,                               //
      0, 0, 0, 1;
  CHECK((c.camera_from_end_effector().matrix() - expected).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("^cT_e maps end-effector coordinates to camera coordinates", "[configuration]") {
  // A camera turned by 90 degrees about Z: the end effector's X axis is the camera's Y axis.
  const CameraConfiguration c = CameraConfiguration::planar(0.1, 0.2, 0.3, std::numbers::pi / 2);
  // P^c = Rz(pi/2) (1, 0, 0) + (0.1, 0.2, 0.3) = (0, 1, 0) + t
  CHECK(near(c.to_camera({1, 0, 0}), {0.1, 1.2, 0.3}));
  // The end-effector origin is at t in the camera frame.
  CHECK(near(c.to_camera({0, 0, 0}), {0.1, 0.2, 0.3}));
  CHECK(near(c.to_end_effector({0.1, 0.2, 0.3}), {0, 0, 0}));
  CHECK(near(c.to_end_effector({0.1, 1.2, 0.3}), {1, 0, 0}));
}

TEST_CASE("the general configuration follows eq. 4.2", "[configuration]") {
  const CameraConfiguration c{0.01, -0.02, 0.05, 0.1, 0.2, 0.3};
  CHECK_FALSE(c.is_planar());
  const RigidTransform t = c.camera_from_end_effector();
  CHECK((t.rotation() - rotation_z(0.1) * rotation_y(0.2) * rotation_x(0.3)).cwiseAbs().maxCoeff() == 0.0);
  CHECK(t.translation_m() == Eigen::Vector3d(0.01, -0.02, 0.05));
  const CameraConfiguration back = CameraConfiguration::from_transform(t);
  CHECK(back.tx_m == c.tx_m);
  CHECK(back.alpha_rad == Approx(0.1));
  CHECK(back.beta_rad == Approx(0.2));
  CHECK(back.gamma_rad == Approx(0.3));
}

TEST_CASE("points go between the camera and end-effector frames and back", "[configuration]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> t(-0.2, 0.2), a(-3.0, 3.0), b(-1.5, 1.5), p(-1.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const CameraConfiguration c{t(rng), t(rng), t(rng), a(rng), b(rng), a(rng)};
    const Eigen::Vector3d pe(p(rng), p(rng), p(rng));
    REQUIRE(near(c.to_end_effector(c.to_camera(pe)), pe, 1e-12));
    REQUIRE(near(c.to_camera(c.to_end_effector(pe)), pe, 1e-12));
    REQUIRE((c.end_effector_from_camera() * c.camera_from_end_effector()).is_approx(RigidTransform(), 1e-12));
    // Distances are kept.
    REQUIRE((c.to_camera(pe) - c.to_camera({0, 0, 0})).norm() == Approx(pe.norm()));
  }
}

TEST_CASE("^rT_l from the two configurations", "[configuration]") {
  StereoCalibration calibration;
  // Cameras at x = -0.03 and +0.03 m of the end effector, 0.1 m behind it: t = -(camera position).
  calibration.left_configuration = CameraConfiguration::planar(0.03, 0.05, 0.1, 0);
  calibration.right_configuration = CameraConfiguration::planar(-0.03, 0.05, 0.1, 0);
  REQUIRE(calibration.has_configuration());
  const RigidTransform r_from_l = calibration.right_from_left_via_end_effector();
  CHECK(r_from_l.is_approx(RigidTransform::translation({-0.06, 0, 0}), 1e-15));
  // A point seen by both cameras.
  const Eigen::Vector3d pe(0.01, 0.02, 0.3);
  CHECK(near(r_from_l.apply(calibration.left_configuration->to_camera(pe)),
             calibration.right_configuration->to_camera(pe)));
  CHECK(calibration.configuration(CameraSide::right) == calibration.right_configuration);
}
