// Transforms of a velocity screw from the end-effector frame to a camera frame (thesis eqs.
// 6.27 and 6.31), from the camera configuration ^cT_e of §4.1.2.
#pragma once

#include <Eigen/Core>

#include "agarre/control/servo_dimensions.hpp"
#include "agarre/vision/camera_configuration.hpp"

namespace agarre::control {

// ^cM_e^6 = [^cR_e, [^ct_e]x ^cR_e; 0, ^cR_e] (eq. 6.31): the screw of the camera, in the camera
// frame, for the screw of the end effector, in its frame (both bodies are rigidly joined).
// It is ViSP's vpVelocityTwistMatrix(^cM_e).
TwistTransform end_effector_to_camera_twist(const vision::CameraConfiguration& configuration);

// ^cM_e of eq. 6.27 (rows and columns (Vx, Vy, Vz, ωz)):
//   [cos α, -sin α, 0, t_y; sin α, cos α, 0, -t_x; 0, 0, 1, 0; 0, 0, 0, 1]
// Defined for the thesis's set-up only (β = γ = 0, CameraConfiguration::is_planar()), where it
// is the (Vx, Vy, Vz, ωz) block of eq. 6.31; the control law uses the general form.
Eigen::Matrix4d end_effector_to_camera_twist_4dof(const vision::CameraConfiguration& planar_configuration);

}  // namespace agarre::control
