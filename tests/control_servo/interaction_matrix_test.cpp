// Interaction matrices (thesis eqs. 6.23, 6.30, 6.25-6.28): hand-computed values, the relation
// between the 4- and 6-d.o.f. forms, and the sign convention checked against the motion of the
// kinematic plant (the thesis's matrices describe the object moving relative to the camera).
#include <catch2/catch.hpp>

#include "agarre/control/interaction_matrix.hpp"
#include "agarre/control/velocity_twist.hpp"
#include "control_scene.hpp"
#include "kinematic_plant.hpp"

using namespace agarre;
using namespace agarre::control;

TEST_CASE("eq. 6.23 at x = 0.1, y = -0.2, Z = 0.5 m") {
  const Eigen::Matrix<double, 2, 4> l = point_interaction_4dof({0.1, -0.2, 0.5});
  Eigen::Matrix<double, 2, 4> expected;
  // [1/Z, 0, -x/Z, -y; 0, 1/Z, -y/Z, x]
  expected << 2.0, 0.0, -0.2, 0.2,  //
      0.0, 2.0, 0.4, 0.1;
  CHECK((l - expected).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("eq. 6.30 at x = 0.1, y = -0.2, Z = 0.5 m") {
  const Eigen::Matrix<double, 2, 6> l = point_interaction_6dof({0.1, -0.2, 0.5});
  Eigen::Matrix<double, 2, 6> expected;
  // [1/Z, 0, -x/Z, -xy, 1 + x^2, -y; 0, 1/Z, -y/Z, -1 - y^2, xy, x]
  expected << 2.0, 0.0, -0.2, 0.02, 1.01, 0.2,  //
      0.0, 2.0, 0.4, -1.04, -0.02, 0.1;
  CHECK((l - expected).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("eq. 6.23 is the (Vx, Vy, Vz, wz) columns of eq. 6.30") {
  for (const PointAtDepth p : {PointAtDepth{0.3, 0.1, 0.2}, PointAtDepth{-0.4, 0.25, 1.5}, PointAtDepth{0, 0, 0.7}}) {
    const auto l4 = point_interaction_4dof(p);
    const auto l6 = point_interaction_6dof(p);
    CHECK(l4.leftCols<3>() == l6.leftCols<3>());
    CHECK(l4.col(3) == l6.col(5));
  }
}

TEST_CASE("for a camera turned only about Z, the stacked 4-dof matrix is eq. 6.23 times eq. 6.27") {
  const vision::CameraConfiguration lc = vision::CameraConfiguration::planar(0.03, 0.05, 0.1, 0.3);
  const vision::CameraConfiguration rc = vision::CameraConfiguration::planar(-0.03, 0.04, 0.12, -0.2);
  const std::array<PointAtDepth, 3> left = {{{0.1, 0.2, 0.3}, {-0.2, 0.05, 0.35}, {0.05, -0.1, 0.4}}};
  const std::array<PointAtDepth, 3> right = {{{-0.1, 0.2, 0.3}, {-0.4, 0.05, 0.35}, {-0.15, -0.1, 0.4}}};
  StackedMatrix<4> l;
  stereo_interaction_matrix(left.data(), right.data(), 3, lc, rc, l);
  REQUIRE(l.rows() == 12);
  for (int i = 0; i < 3; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const Eigen::Matrix<double, 2, 4> expected_l = point_interaction_4dof(left[ui]) * end_effector_to_camera_twist_4dof(lc);
    const Eigen::Matrix<double, 2, 4> expected_r = point_interaction_4dof(right[ui]) * end_effector_to_camera_twist_4dof(rc);
    CHECK((l.middleRows<2>(2 * i) - expected_l).cwiseAbs().maxCoeff() < 1e-14);
    CHECK((l.middleRows<2>(6 + 2 * i) - expected_r).cwiseAbs().maxCoeff() < 1e-14);
  }
}

namespace {

// s after moving the end effector by `screw` for dt, minus s before: the measured ṡ dt.
FeatureVector measured_change(const testing::KinematicPlant& start, const Twist& screw, double dt) {
  testing::KinematicPlant moved = start;
  moved.apply(screw, dt);
  FeatureVector before;
  FeatureVector after;
  normalised_features(start.truth().head, start.observe(3), before);
  normalised_features(start.truth().head, moved.observe(3), after);
  return after - before;
}

}  // namespace

TEST_CASE("the thesis's matrix maps the end effector's screw to minus the feature velocity (sign convention)") {
  // A general mount (beta, gamma != 0) too: the 4-dof product must stay exact there.
  vision::StereoCalibration calib = testing::sim_calibration();
  const bool tilted = GENERATE(false, true);
  if (tilted) {
    calib.left_configuration->beta_rad = 0.05;
    calib.left_configuration->gamma_rad = -0.04;
    calib.right_configuration->beta_rad = -0.03;
  }
  const testing::KinematicPlant plant(calib, testing::grasp_scene_points(calib),
                                      testing::pose_offset(0.01, -0.02, 0.015, 3, -2, 10));
  std::array<PointAtDepth, 3> left{};
  std::array<PointAtDepth, 3> right{};
  for (int i = 0; i < 3; ++i) {
    for (const vision::CameraSide side : {vision::CameraSide::left, vision::CameraSide::right}) {
      const Eigen::Vector3d p = plant.in_camera(i, side);
      (side == vision::CameraSide::left ? left : right)[static_cast<std::size_t>(i)] = {p.x() / p.z(), p.y() / p.z(), p.z()};
    }
  }
  StackedMatrix<6> l6;
  StackedMatrix<4> l4;
  stereo_interaction_matrix(left.data(), right.data(), 3, *calib.left_configuration, *calib.right_configuration, l6);
  stereo_interaction_matrix(left.data(), right.data(), 3, *calib.left_configuration, *calib.right_configuration, l4);

  const double dt = 1e-6;
  Twist screw;
  screw << 0.05, -0.03, 0.08, 0.4, -0.3, 0.6;
  const FeatureVector ds = measured_change(plant, screw, dt);
  const FeatureVector predicted6 = -l6 * screw * dt;  // the object moves by -screw relative to the camera
  CHECK((ds - predicted6).cwiseAbs().maxCoeff() < 1e-3 * ds.cwiseAbs().maxCoeff());

  Twist screw4;
  screw4 << 0.05, -0.03, 0.08, 0.0, 0.0, 0.6;
  const FeatureVector ds4 = measured_change(plant, screw4, dt);
  const Eigen::Vector4d r4(0.05, -0.03, 0.08, 0.6);
  const FeatureVector predicted4 = -l4 * r4 * dt;
  CHECK((ds4 - predicted4).cwiseAbs().maxCoeff() < 1e-3 * ds4.cwiseAbs().maxCoeff());
  // ...and the opposite sign is far off: the check can fail.
  CHECK((ds4 + predicted4).cwiseAbs().maxCoeff() > 1.0 * ds4.cwiseAbs().maxCoeff());
}
