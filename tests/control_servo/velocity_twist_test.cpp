// Velocity transforms from the end effector to a camera (thesis eqs. 6.27, 6.31): eq. 6.27 is a
// block of eq. 6.31 for the thesis's set-up, and eq. 6.31 gives the camera's screw measured on
// the kinematic plant.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "agarre/control/velocity_twist.hpp"
#include "kinematic_plant.hpp"

using namespace agarre;
using namespace agarre::control;

TEST_CASE("eq. 6.27 is the (Vx, Vy, Vz, wz) block of eq. 6.31 for a camera turned about Z") {
  const vision::CameraConfiguration c = vision::CameraConfiguration::planar(0.03, -0.05, 0.1, 0.4);
  const TwistTransform m6 = end_effector_to_camera_twist(c);
  const Eigen::Matrix4d m4 = end_effector_to_camera_twist_4dof(c);
  const int idx[4] = {0, 1, 2, 5};
  for (int r = 0; r < 4; ++r) {
    for (int k = 0; k < 4; ++k) CHECK(m4(r, k) == Approx(m6(idx[r], idx[k])).margin(1e-15));
  }
  // The rows of wx, wy get nothing from (Vx, Vy, Vz, wz): the four d.o.f. are closed.
  for (const int k : idx) {
    CHECK(m6(3, k) == Approx(0.0).margin(1e-15));
    CHECK(m6(4, k) == Approx(0.0).margin(1e-15));
  }
  // Hand values: cos 0.4 = 0.921061, sin 0.4 = 0.389418, t_y = -0.05, -t_x = -0.03.
  CHECK(m4(0, 0) == Approx(0.9210609940));
  CHECK(m4(0, 1) == Approx(-0.3894183423));
  CHECK(m4(0, 3) == Approx(-0.05));
  CHECK(m4(1, 3) == Approx(-0.03));
}

TEST_CASE("eq. 6.31 gives the camera's screw for the end effector's screw (finite motion of the plant)") {
  const vision::CameraConfiguration c{0.03, 0.05, 0.1, 0.3, -0.2, 0.15};
  const vision::RigidTransform c_T_e = c.camera_from_end_effector();
  Twist screw;
  screw << 0.1, -0.2, 0.05, 0.3, 0.2, -0.4;
  const double dt = 1e-7;
  // The camera's displacement in its own frame: ^cT_e exp(ξ dt) ^eT_c.
  const vision::RigidTransform moved = c_T_e * control::testing::exp_twist(screw, dt) * c_T_e.inverse();
  const Eigen::AngleAxisd rotation(moved.rotation());
  Twist measured;
  measured.head<3>() = moved.translation_m() / dt;
  measured.tail<3>() = rotation.axis() * rotation.angle() / dt;
  const Twist predicted = end_effector_to_camera_twist(c) * screw;
  CHECK((measured - predicted).cwiseAbs().maxCoeff() < 1e-6);
}
