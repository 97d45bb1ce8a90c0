// The two-finger gripper as the grasp search sees it (thesis §5.2.7: "the only a priori
// information is the geometry of the gripper"): finger width and opening range, in pixels.
#pragma once

namespace agarre::grasp {

struct GripperModel {
  // Width of a fingertip projected on the image (2k in figure 5.2), px.
  double finger_width_px = 10.0;
  // Feasible distances between the two contact points, px (§5.2.6: a feasibility
  // condition, not an evaluation factor).
  double min_opening_px = 0.0;
  double max_opening_px = 1000.0;
  // The finger pads' footprint (finger_pads.hpp), used when SearchParams::check_finger_pads:
  // the pad's width across the grasp line, and how far outside its contact it sweeps along the
  // line (the pre-grasp clearance plus the pad's thickness), px.
  double pad_width_px = 0.0;
  double pad_reach_px = 0.0;
  bool operator==(const GripperModel&) const = default;
};

// Pinhole projection of a length seen fronto-parallel at `depth_m`: width * f / depth, px.
// Throws std::invalid_argument naming the argument when a value is not positive and finite.
double projected_width_px(double width_m, double depth_m, double focal_length_px);

// The k of the k-torsion for a finger of that projected width: the neighbourhood of 2k points
// around a point covers the fingertip (contour points are about one pixel apart), at least 1.
int k_from_finger_width(double finger_width_px);

// Throws std::invalid_argument naming the field when the model is not usable.
void validate(const GripperModel& gripper);

}  // namespace agarre::grasp
