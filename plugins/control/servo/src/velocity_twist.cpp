#include "agarre/control/velocity_twist.hpp"

#include <cmath>

namespace agarre::control {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& t) {
  Eigen::Matrix3d m;
  m << 0.0, -t.z(), t.y(), t.z(), 0.0, -t.x(), -t.y(), t.x(), 0.0;
  return m;
}

}  // namespace

TwistTransform end_effector_to_camera_twist(const vision::CameraConfiguration& configuration) {
  const vision::RigidTransform c_T_e = configuration.camera_from_end_effector();
  const Eigen::Matrix3d& r = c_T_e.rotation();
  TwistTransform m;
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 3>() = skew(c_T_e.translation_m()) * r;  // [^ct_e]x ^cR_e
  m.bottomLeftCorner<3, 3>().setZero();
  m.bottomRightCorner<3, 3>() = r;
  return m;
}

Eigen::Matrix4d end_effector_to_camera_twist_4dof(const vision::CameraConfiguration& c) {
  const double cos_a = std::cos(c.alpha_rad);
  const double sin_a = std::sin(c.alpha_rad);
  Eigen::Matrix4d m;
  m << cos_a, -sin_a, 0.0, c.ty_m,  //
      sin_a, cos_a, 0.0, -c.tx_m,   //
      0.0, 0.0, 1.0, 0.0,           //
      0.0, 0.0, 0.0, 1.0;
  return m;
}

}  // namespace agarre::control
