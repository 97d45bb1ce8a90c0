// The model of the stereo head (§4.1.1): frames, validation and the warnings about assumptions.
#include "agarre/vision/stereo_head.hpp"

#include <catch2/catch.hpp>

using namespace agarre::vision;

namespace {

StereoHead ideal_head() {
  StereoHead h;
  h.left = CameraIntrinsics::centred(0.004, 6e-6, 640, 480);
  h.right = h.left;
  h.baseline_m = 0.06;
  return h;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).cwiseAbs().maxCoeff() < 1e-12; }

}  // namespace

TEST_CASE("the ideal head is a translation by -b along X from left to right (eq. 4.5)", "[stereo_head]") {
  const StereoHead h = ideal_head();
  const RigidTransform r_from_l = h.right_from_left_or_ideal();
  CHECK(r_from_l.rotation() == Eigen::Matrix3d::Identity());
  CHECK(r_from_l.translation_m() == Eigen::Vector3d(-0.06, 0, 0));
  // X^r = X^l - b, Y^r = Y^l, Z^r = Z^l (eqs. 4.11-4.13 as corrected in docs/calibration.md).
  CHECK(near(h.transfer({0.1, 0.2, 1.0}, CameraSide::left, CameraSide::right), {0.04, 0.2, 1.0}));
  CHECK(near(h.transfer({0.04, 0.2, 1.0}, CameraSide::right, CameraSide::left), {0.1, 0.2, 1.0}));
  CHECK(near(h.transfer({0.04, 0.2, 1.0}, CameraSide::right, CameraSide::right), {0.04, 0.2, 1.0}));
  CHECK(h.problems().empty());
  CHECK(h.warnings().empty());
}

TEST_CASE("a measured ^rT_l replaces the ideal one", "[stereo_head]") {
  StereoHead h = ideal_head();
  h.right_from_left = RigidTransform::from_rpy({-0.06, 0.001, 0}, {0, 0.001, 0});
  CHECK(h.right_from_left_or_ideal().is_approx(*h.right_from_left, 0.0));
  CHECK(h.camera_from_camera(CameraSide::left, CameraSide::right).is_approx(h.right_from_left->inverse(), 0.0));
  CHECK(h.problems().empty());
  CHECK(h.warnings().empty());  // 0.06 deg, 1 mm off-axis: within tolerance
}

TEST_CASE("problems of a stereo head", "[stereo_head]") {
  StereoHead h = ideal_head();
  h.baseline_m = 0;
  h.right.width_px = 800;
  CHECK(h.problems() == std::vector<std::string>{"baseline_m must be positive and finite, got 0",
                                                 "left and right image sizes differ (640x480 vs 800x480)"});
  h = ideal_head();
  h.left.f_m = -1;
  CHECK(h.problems() == std::vector<std::string>{"left camera: f_m must be positive and finite, got -1"});
  h = ideal_head();
  h.right_from_left = RigidTransform::translation({0.06, 0, 0});  // right camera on the left
  CHECK(h.problems() ==
        std::vector<std::string>{"right_from_left puts the right camera at x = -0.06 m in the left camera's frame; it "
                                 "must be on the +X side (eq. 4.5: ^rt_l = (-b, 0, 0)): are left and right swapped?"});
}

TEST_CASE("warnings when the thesis's assumptions do not hold", "[stereo_head]") {
  StereoHead h = ideal_head();
  h.right.ku = 1.03;
  CHECK(h.warnings() ==
        std::vector<std::string>{"left and right focal lengths differ by 2.9% (fx 666.7 vs 686.7 px, fy 666.7 vs "
                                 "666.7 px): reconstruction (eq. 4.6) assumes identical cameras"});
  h = ideal_head();
  h.right_from_left = RigidTransform::from_rpy({-0.07, 0, 0}, {0, 0.05, 0});
  CHECK(h.warnings() ==
        std::vector<std::string>{"right_from_left places the cameras 0.07 m apart but baseline_m is 0.06",
                                 "right_from_left rotates the right camera by 2.86 deg: the model assumes parallel "
                                 "optical axes (eq. 4.3); reconstruction ignores the rotation",
                                 "right_from_left offsets the right camera 2.86 deg off the X axis: the model assumes "
                                 "a horizontal baseline (eq. 4.4)"});
  h = ideal_head();
  h.right_from_left = RigidTransform::translation({-0.06, 0.01, 0});
  CHECK(h.warnings() == std::vector<std::string>{
                            "right_from_left places the cameras 0.0608276253029822 m apart but baseline_m is 0.06",
                            "right_from_left offsets the right camera 9.46 deg off the X axis: the model assumes a "
                            "horizontal baseline (eq. 4.4)"});
}
