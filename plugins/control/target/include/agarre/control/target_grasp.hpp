// The model of the target grasp (thesis §6.4.2, figure 6.3, eqs. 6.7-6.11): the target grasp
// points parallel to the landmark segment, centred on its normal line, at a distance from it.
#pragma once

#include <Eigen/Core>

#include "agarre/control/landmark_segment.hpp"

namespace agarre::control {

// The inputs boxed in figure 6.3.
struct TargetGraspParams {
  double landmark_distance_m = 0.0;  // d_ln,g: from the landmark segment to the grasp segment
  double grasp_size_m = 0.0;         // d_g1,2: between the grasp points
  int side = 1;                      // side_g1,2: -1 puts P_g1* on the side of P_ln1, +1 on P_ln2's
};

struct TargetGraspPoints {
  Eigen::Vector3d g1_m = Eigen::Vector3d::Zero();      // P_g1^c*
  Eigen::Vector3d g2_m = Eigen::Vector3d::Zero();      // P_g2^c*
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // P_gc^c*
};

//   P_gc* = P_lnc + d_ln,g V_lnn                      (6.7)
//   P_g1* = P_gc* + side d_g1,2 / 2 V_ln              (6.8, printed with d_g1,2^2 / 2)
//   P_g2* = P_gc* - side d_g1,2 / 2 V_ln              (6.9, printed as P_g1*)
// in the frame of the camera `landmark` is expressed in; projected with eqs. 6.10-6.11
// (vision::project).
TargetGraspPoints target_grasp(const LandmarkSegment& landmark, const TargetGraspParams& params);

}  // namespace agarre::control
