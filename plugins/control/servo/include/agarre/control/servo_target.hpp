// s* of the control law (thesis §6.3.2): where each feature point must appear in both images,
// and its depth there, at which the interaction matrix is evaluated (eq. 6.24).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "agarre/control/servo_dimensions.hpp"
#include "agarre/control/visual_features.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::control {

struct ServoTargetPoint {
  StereoPixel pixels;          // p* in the left and the right image
  double left_depth_m = 0.0;   // Z* in the left camera frame
  double right_depth_m = 0.0;  // Z* in the right camera frame
  friend bool operator==(const ServoTargetPoint&, const ServoTargetPoint&) = default;
};

// [0] and [1] are the target grasp points, then the targets of the extra points, in the order of
// ServoFeatures. `feasible` is the target generator's verdict (§6.4.4): the law does not move
// towards an infeasible target.
struct ServoTarget {
  std::array<ServoTargetPoint, kMaxFeaturePoints> points{};
  int point_count = 0;
  bool feasible = true;
  friend bool operator==(const ServoTarget&, const ServoTarget&) = default;
};

struct ServoTargetResult {
  std::optional<ServoTarget> target;
  std::string error;  // why not, when there is no target
};

// The target whose depths are reconstructed (eqs. 4.6-4.8) from the target pixels, which are a
// stereo correspondence: what a controller does when it is given only where the points must
// appear. `pixels` holds `point_count` points (2 .. kMaxFeaturePoints).
ServoTargetResult make_servo_target(const vision::StereoHead& head, const StereoPixel* pixels, int point_count);

// Why `target` cannot be used with `point_count` feature points; empty when it can.
std::string invalid_target_reason(const ServoTarget& target, int point_count);

}  // namespace agarre::control
