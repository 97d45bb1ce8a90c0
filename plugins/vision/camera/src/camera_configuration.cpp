#include "agarre/vision/camera_configuration.hpp"

namespace agarre::vision {

CameraConfiguration CameraConfiguration::planar(double tx_m, double ty_m, double tz_m, double alpha_rad) {
  return {tx_m, ty_m, tz_m, alpha_rad, 0.0, 0.0};
}

CameraConfiguration CameraConfiguration::from_transform(const RigidTransform& camera_from_end_effector) {
  const Eigen::Vector3d& t = camera_from_end_effector.translation_m();
  const RpyAngles a = camera_from_end_effector.rpy();
  return {t.x(), t.y(), t.z(), a.alpha_rad, a.beta_rad, a.gamma_rad};
}

RigidTransform CameraConfiguration::camera_from_end_effector() const {
  return RigidTransform::from_rpy({tx_m, ty_m, tz_m}, {alpha_rad, beta_rad, gamma_rad});
}

RigidTransform CameraConfiguration::end_effector_from_camera() const { return camera_from_end_effector().inverse(); }

Eigen::Vector3d CameraConfiguration::to_camera(const Eigen::Vector3d& point_in_end_effector_m) const {
  return camera_from_end_effector().apply(point_in_end_effector_m);
}

Eigen::Vector3d CameraConfiguration::to_end_effector(const Eigen::Vector3d& point_in_camera_m) const {
  return end_effector_from_camera().apply(point_in_camera_m);
}

}  // namespace agarre::vision
