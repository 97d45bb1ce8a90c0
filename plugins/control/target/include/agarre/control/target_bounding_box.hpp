// The model of the bounding box of the object at its target position (thesis §6.4.3, figure
// 6.4, eqs. 6.12-6.17): a grasp-aligned box whose base segment lies on the landmark segment's
// line and which extends into the free-space subplane.
#pragma once

#include <array>

#include <Eigen/Core>

#include "agarre/control/landmark_segment.hpp"

namespace agarre::control {

// The inputs boxed in figure 6.4.
struct TargetBoxParams {
  double w1_m = 0.0;  // w_bb1: from the landmark centre to P_bb1* along the base (grasp point 1's side)
  double w2_m = 0.0;  // w_bb2: from the landmark centre to P_bb4* (grasp point 2's side)
  double h_m = 0.0;   // h_bb: the box's height, along V_lnn
  int side = 1;       // side_g1,2, the same as the target grasp's
};

//   P_bb1* = P_lnc + side w_bb1 V_ln     (printed 6.1, for 6.12)
//   P_bb4* = P_lnc - side w_bb2 V_ln     (printed 6.19, for 6.13)
//   P_bb2* = P_bb1* + h_bb V_lnn         (6.14)
//   P_bb3* = P_bb4* + h_bb V_lnn         (6.15)
// [0..3] = P_bb1* .. P_bb4*, in the frame of the camera `landmark` is expressed in; projected with
// eqs. 6.16-6.17 (vision::project).
std::array<Eigen::Vector3d, 4> target_bounding_box(const LandmarkSegment& landmark, const TargetBoxParams& params);

}  // namespace agarre::control
