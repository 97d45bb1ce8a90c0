// 3D point from a stereo correspondence (thesis eqs. 4.6-4.8), in the frame of either camera.
//
// As the thesis recommends (end of §4.1.1), the point is computed directly in the frame of the
// camera asked for, from that camera's intrinsics, rather than in one frame and moved to the other
// with ^rT_l (eqs. 4.11-4.13): the cameras are assumed identical, parallel and without distortion.
//   d   = (u^l - u0^l) - (u^r - u0^r)            disparity, pixels
//   Z^c = b_{l,r} F_u^c / (d_u^c d)               (4.6)
//   X^c = Z^c d_u^c (u^c - u0^c) / F_u^c          (4.7)
//   Y^c = Z^c d_v^c (v^c - v0^c) / F_v^c          (4.8)
// Eq. 4.6 takes |d|; here a negative disparity is refused instead, because in a head whose right
// camera is on the right it only comes from a wrong match or from swapped images, and |d| would
// turn either into a plausible but wrong point.
#pragma once

#include <Eigen/Core>

#include "agarre/vision/pixel.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::vision {

enum class ReconstructionStatus {
  ok,
  non_finite_input,     // a pixel coordinate is NaN or infinite
  outside_left_image,   // the left pixel is not on the left image
  outside_right_image,  // the right pixel is not on the right image
  zero_disparity,       // d = 0: the point is at infinity
  negative_disparity,   // d < 0: behind the head, a wrong match, or left and right swapped
};
const char* to_string(ReconstructionStatus status);

struct Reconstruction {
  ReconstructionStatus status = ReconstructionStatus::non_finite_input;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // (X^c, Y^c, Z^c); set only when ok()
  double disparity_px = 0.0;                          // d, set once both pixels are on their images
  double vertical_disparity_px = 0.0;  // (v^l - v0^l) - (v^r - v0^r): 0 for an exact match in the ideal head

  bool ok() const { return status == ReconstructionStatus::ok; }
};

// The head must be usable (StereoHead::problems() empty).
Reconstruction reconstruct(const StereoHead& head, const Pixel& left, const Pixel& right, CameraSide frame);

}  // namespace agarre::vision
