#include "agarre/vision/reconstruction.hpp"

#include <cmath>

namespace agarre::vision {

const char* to_string(ReconstructionStatus status) {
  switch (status) {
    case ReconstructionStatus::ok:
      return "ok";
    case ReconstructionStatus::non_finite_input:
      return "non-finite pixel coordinates";
    case ReconstructionStatus::outside_left_image:
      return "left pixel outside the left image";
    case ReconstructionStatus::outside_right_image:
      return "right pixel outside the right image";
    case ReconstructionStatus::zero_disparity:
      return "zero disparity (point at infinity)";
    case ReconstructionStatus::negative_disparity:
      return "negative disparity (wrong match or swapped images)";
  }
  return "unknown";
}

Reconstruction reconstruct(const StereoHead& head, const Pixel& left, const Pixel& right, CameraSide frame) {
  Reconstruction out;
  if (!(std::isfinite(left.u_px) && std::isfinite(left.v_px) && std::isfinite(right.u_px) &&
        std::isfinite(right.v_px))) {
    return out;  // non_finite_input
  }
  if (!head.left.contains(left)) {
    out.status = ReconstructionStatus::outside_left_image;
    return out;
  }
  if (!head.right.contains(right)) {
    out.status = ReconstructionStatus::outside_right_image;
    return out;
  }
  out.disparity_px = (left.u_px - head.left.u0_px) - (right.u_px - head.right.u0_px);
  out.vertical_disparity_px = (left.v_px - head.left.v0_px) - (right.v_px - head.right.v0_px);
  if (out.disparity_px == 0.0) {
    out.status = ReconstructionStatus::zero_disparity;
    return out;
  }
  if (out.disparity_px < 0.0) {
    out.status = ReconstructionStatus::negative_disparity;
    return out;
  }
  const CameraIntrinsics& c = head.camera(frame);
  const Pixel& p = frame == CameraSide::left ? left : right;
  const double z = head.baseline_m * c.F_u_m() / (c.du_m * out.disparity_px);  // eq. 4.6
  out.point_m = {z * c.du_m * (p.u_px - c.u0_px) / c.F_u_m(),                  // eq. 4.7
                 z * c.dv_m * (p.v_px - c.v0_px) / c.F_v_m(),                  // eq. 4.8
                 z};
  out.status = ReconstructionStatus::ok;
  return out;
}

}  // namespace agarre::vision
