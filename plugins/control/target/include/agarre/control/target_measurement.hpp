// The inputs of the target models measured on the current view (thesis algorithms 6.3 and 6.4):
// the grasp size d_g1,2, the distance d_bl,g from the grasp to the base segment (which becomes
// d_ln,g at the target), the sign side_g1,2, and the box's w_bb1, w_bb2, h_bb.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "agarre/control/grasp_aligned_box.hpp"
#include "agarre/control/landmark_segment.hpp"
#include "agarre/control/target_bounding_box.hpp"
#include "agarre/control/target_grasp.hpp"

namespace agarre::control {

struct TargetParameters {
  TargetGraspParams grasp;  // d_ln,g = d_bl,g, d_g1,2, side_g1,2
  TargetBoxParams box;      // w_bb1, w_bb2, h_bb, side_g1,2
  Eigen::Vector3d g1_m = Eigen::Vector3d::Zero();  // P_g1^l, the current grasp point 1 (left frame)
  Eigen::Vector3d g2_m = Eigen::Vector3d::Zero();
  int base_side = 0;        // which width side is the base: 0 the (v'min) side, 1 the (v'max) side
  GraspAlignedBox current_box;
};

struct TargetMeasurement {
  std::optional<TargetParameters> parameters;
  std::string error;
};

// All in the left camera frame. The sign keeps the object's handedness: the target grasp and box
// are a rotation of the current ones in their plane, never a mirror image (the thesis's
// substitution of grasp point 1 into the line l_gl,bl, with the line oriented by the landmark's
// handedness; docs/control.md). The base is the width side nearer to the grasp (algorithm 6.3),
// except on a tie, and when its target would turn the grasp by more than `max_turn_deg` (180:
// never, the thesis): then the side needing the smaller turn (docs/control.md, departures 15, 18).
TargetMeasurement measure_target_parameters(const vision::StereoHead& head, const GraspView& view,
                                            const LandmarkSegment& left_landmark, double max_turn_deg = 180.0);

}  // namespace agarre::control
