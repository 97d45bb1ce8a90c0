#include "agarre/vision/projection.hpp"

namespace agarre::vision {

const char* to_string(ProjectionStatus status) {
  switch (status) {
    case ProjectionStatus::ok:
      return "ok";
    case ProjectionStatus::outside_image:
      return "outside the image";
    case ProjectionStatus::behind_camera:
      return "behind the camera (Z <= 0)";
    case ProjectionStatus::non_finite_input:
      return "non-finite input";
  }
  return "unknown";
}

Projection project(const CameraIntrinsics& camera, const Eigen::Vector3d& p) {
  Projection out;
  if (!p.allFinite()) return out;  // non_finite_input
  if (!(p.z() > 0.0)) {
    out.status = ProjectionStatus::behind_camera;
    return out;
  }
  out.pixel.u_px = camera.u0_px + camera.F_u_m() * p.x() / (camera.du_m * p.z());  // eq. 4.14
  out.pixel.v_px = camera.v0_px + camera.F_v_m() * p.y() / (camera.dv_m * p.z());  // eq. 4.15
  out.status = camera.contains(out.pixel) ? ProjectionStatus::ok : ProjectionStatus::outside_image;
  return out;
}

StereoProjection project_stereo(const StereoHead& head, const Eigen::Vector3d& point_m, CameraSide frame) {
  const Eigen::Vector3d in_left = head.transfer(point_m, frame, CameraSide::left);
  const Eigen::Vector3d in_right = head.transfer(point_m, frame, CameraSide::right);
  return {project(head.left, in_left), project(head.right, in_right)};
}

}  // namespace agarre::vision
