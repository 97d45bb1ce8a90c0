#include "agarre/control/landmark_segment.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "agarre/vision/reconstruction.hpp"

namespace agarre::control {

int LandmarkSegment::handedness() const { return direction.cross(normal).z() >= 0.0 ? 1 : -1; }

namespace {

// Below this |cos| between the segment's normal and the border's outward direction, the
// segment runs towards the border and neither side of it is the fingers' side.
constexpr double kMinNormalAlignment = 0.2;

}  // namespace

LandmarkRecovery recover_landmark(const vision::StereoHead& head, const LandmarkImage& landmark,
                                  vision::CameraSide frame) {
  LandmarkRecovery out;
  const vision::CameraIntrinsics& camera = head.camera(frame);
  std::array<Eigen::Vector3d, 2> extrema;
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const vision::Reconstruction r = vision::reconstruct(head, landmark.left[k], landmark.right[k], frame);
    if (!r.ok()) {
      out.error = "landmark extremum " + std::to_string(i + 1) + " cannot be reconstructed: " + vision::to_string(r.status);
      return out;
    }
    extrema[k] = r.point_m;
  }
  // The model's plane is parallel to the image planes: both extrema at their mean depth, each
  // on its own line of sight.
  const double depth = 0.5 * (extrema[0].z() + extrema[1].z());
  const std::array<vision::Pixel, 2>& pixels = frame == vision::CameraSide::left ? landmark.left : landmark.right;
  LandmarkSegment s;
  const Eigen::Vector2d x1 = camera.normalised(pixels[0]);
  const Eigen::Vector2d x2 = camera.normalised(pixels[1]);
  s.p1_m = {depth * x1.x(), depth * x1.y(), depth};
  s.p2_m = {depth * x2.x(), depth * x2.y(), depth};
  s.centre_m = 0.5 * (s.p1_m + s.p2_m);
  s.length_m = (s.p2_m - s.p1_m).norm();
  if (!(s.length_m > 1e-9)) {
    out.error = "the landmark extrema coincide: the segment has no direction";
    return out;
  }
  s.direction = (s.p2_m - s.p1_m) / s.length_m;
  const Eigen::Vector3d turned{-s.direction.y(), s.direction.x(), 0.0};  // +90° about Z
  // X along u, Y along v: the outward direction of the border in the image is the same in 3D.
  const Eigen::Vector2d outward = outward_direction(landmark.finger_border);
  const double alignment = turned.x() * outward.x() + turned.y() * outward.y();
  if (std::abs(alignment) < kMinNormalAlignment) {
    out.error = std::string("the landmark segment runs towards the ") + to_string(landmark.finger_border) +
                " border (the fingers' side): neither of its sides is the free-space side";
    return out;
  }
  s.normal = alignment < 0.0 ? turned : Eigen::Vector3d(-turned);  // away from the fingers
  out.segment = s;
  return out;
}

}  // namespace agarre::control
