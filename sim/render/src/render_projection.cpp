#include "agarre/sim/render_projection.hpp"

namespace agarre::sim {

Eigen::Matrix4d clip_from_camera(const vision::CameraIntrinsics& camera, double near_m, double far_m) {
  const double w = camera.width_px;
  const double h = camera.height_px;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  // x_ndc = 2 (u + 0.5) / W - 1 with u = u0 + fx X / Z, multiplied through by w_clip = Z.
  m(0, 0) = 2.0 * camera.fx_px() / w;
  m(0, 2) = (2.0 * camera.u0_px + 1.0) / w - 1.0;
  m(1, 1) = 2.0 * camera.fy_px() / h;
  m(1, 2) = (2.0 * camera.v0_px + 1.0) / h - 1.0;
  m(2, 2) = (far_m + near_m) / (far_m - near_m);
  m(2, 3) = -2.0 * far_m * near_m / (far_m - near_m);
  m(3, 2) = 1.0;
  return m;
}

vision::Pixel pixel_from_clip(const Eigen::Vector4d& clip, int width_px, int height_px) {
  const double x_ndc = clip.x() / clip.w();
  const double y_ndc = clip.y() / clip.w();
  return {(x_ndc + 1.0) * 0.5 * width_px - 0.5, (y_ndc + 1.0) * 0.5 * height_px - 0.5};
}

}  // namespace agarre::sim
