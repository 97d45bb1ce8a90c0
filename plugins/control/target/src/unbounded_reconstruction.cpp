#include "unbounded_reconstruction.hpp"

#include <cmath>

namespace agarre::control {

std::optional<Eigen::Vector3d> reconstruct_unbounded(const vision::StereoHead& head, const vision::Pixel& left,
                                                     const vision::Pixel& right, vision::CameraSide frame) {
  if (!(std::isfinite(left.u_px) && std::isfinite(left.v_px) && std::isfinite(right.u_px) && std::isfinite(right.v_px)))
    return std::nullopt;
  const double disparity = (left.u_px - head.left.u0_px) - (right.u_px - head.right.u0_px);
  if (!(disparity > 0.0)) return std::nullopt;
  const vision::CameraIntrinsics& c = head.camera(frame);
  const double z = head.baseline_m * c.fx_px() / disparity;  // eq. 4.6: b F_u / (d_u d)
  const Eigen::Vector2d xy = c.normalised(frame == vision::CameraSide::left ? left : right);
  return Eigen::Vector3d(z * xy.x(), z * xy.y(), z);  // eqs. 4.7-4.8
}

}  // namespace agarre::control
