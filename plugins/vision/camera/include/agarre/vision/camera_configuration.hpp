// Model of camera configuration (thesis §4.1.2, table 4.4): the fixed transform ^cT_e between the
// end-effector frame e and the frame of camera c of a stereo head mounted on the arm.
#pragma once

#include <Eigen/Core>

#include "agarre/vision/rigid_transform.hpp"

namespace agarre::vision {

// The manifold ^c x_e = {t_x, t_y, t_z, alpha, beta, gamma} of ^cT_e (eq. 4.18), which maps
// end-effector coordinates to camera coordinates: P^c = ^cR_e P^e + ^ct_e. So (t_x, t_y, t_z) are
// the coordinates of the end-effector origin in the camera frame, and the rotation follows the RPY
// convention of eq. 4.2. The thesis's set-up (eq. 4.19) has beta = gamma = 0: the Z axes of the
// camera and the end effector are parallel and the camera is only turned about Z by alpha.
struct CameraConfiguration {
  double tx_m = 0.0;       // ^c t_{x_e}
  double ty_m = 0.0;       // ^c t_{y_e}
  double tz_m = 0.0;       // ^c t_{z_e}
  double alpha_rad = 0.0;  // ^c α_e, about Z
  double beta_rad = 0.0;   // ^c β_e, about Y (0 in eq. 4.19)
  double gamma_rad = 0.0;  // ^c γ_e, about X (0 in eq. 4.19)

  // The four-parameter form of eq. 4.19.
  static CameraConfiguration planar(double tx_m, double ty_m, double tz_m, double alpha_rad);
  // The configuration whose ^cT_e is `camera_from_end_effector` (any rigid transform).
  static CameraConfiguration from_transform(const RigidTransform& camera_from_end_effector);

  // Whether this is the simplified form of eq. 4.19 (beta = gamma = 0).
  bool is_planar() const { return beta_rad == 0.0 && gamma_rad == 0.0; }

  RigidTransform camera_from_end_effector() const;  // ^cT_e
  RigidTransform end_effector_from_camera() const;  // ^eT_c = (^cT_e)^-1

  // P^c from P^e, and back.
  Eigen::Vector3d to_camera(const Eigen::Vector3d& point_in_end_effector_m) const;
  Eigen::Vector3d to_end_effector(const Eigen::Vector3d& point_in_camera_m) const;

  friend bool operator==(const CameraConfiguration&, const CameraConfiguration&) = default;
};

}  // namespace agarre::vision
