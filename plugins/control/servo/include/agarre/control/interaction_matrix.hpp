// Interaction matrices of point features (thesis §6.5.2): per point (eqs. 6.23, 6.30), per
// camera stacked (6.25), and combined for the stereo head through each camera's velocity
// transform to the end effector (6.26-6.28).
//
// Sign convention. The thesis's matrices relate the motion of the OBJECT relative to the camera
// to ṡ: they are exactly the negative of the usual (ViSP's vpFeaturePoint) matrices, which
// relate the motion of the CAMERA in a static scene to ṡ. The functions here return the
// thesis's matrices as printed; control_law.hpp turns them into an end-effector command
// (docs/control.md, "Sign convention").
#pragma once

#include <Eigen/Core>

#include "agarre/control/servo_dimensions.hpp"
#include "agarre/vision/camera_configuration.hpp"

namespace agarre::control {

// A point feature where the matrix is evaluated: normalised coordinates and depth Z > 0.
struct PointAtDepth {
  double x = 0.0;
  double y = 0.0;
  double depth_m = 1.0;  // Z of the point in the camera frame
};

// Eq. 6.23: columns (Vx, Vy, Vz, ωz), rows (x, y).
Eigen::Matrix<double, 2, 4> point_interaction_4dof(const PointAtDepth& p);
// Eq. 6.30: columns (Vx, Vy, Vz, ωx, ωy, ωz).
Eigen::Matrix<double, 2, 6> point_interaction_6dof(const PointAtDepth& p);

// The stacked matrix of the stereo head for `mode`, rows in the order of s (eq. 6.1: every
// point in the left camera, then in the right one), columns the end-effector screw:
//   L_s = [L_s^l · ^lM_e ; L_s^r · ^rM_e]                                  (eqs. 6.25, 6.28)
// `left` and `right` hold point_count points each. For the four d.o.f. the product is taken as
// L6 · ^cV_e · S, S selecting (Vx, Vy, Vz, ωz): it equals eq. 6.23 times eq. 6.27 when the
// camera is only turned about Z (the thesis's set-up, eq. 4.19), and stays exact for a camera
// configuration with β or γ ≠ 0, where eq. 6.27 drops the coupling of ωz into ωx and ωy.
void stereo_interaction_matrix(const PointAtDepth* left, const PointAtDepth* right, int point_count,
                               const vision::CameraConfiguration& left_configuration,
                               const vision::CameraConfiguration& right_configuration, StackedMatrix<4>& out);
void stereo_interaction_matrix(const PointAtDepth* left, const PointAtDepth* right, int point_count,
                               const vision::CameraConfiguration& left_configuration,
                               const vision::CameraConfiguration& right_configuration, StackedMatrix<6>& out);

}  // namespace agarre::control
