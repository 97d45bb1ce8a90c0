// Model of the stereo head (thesis §4.1.1, tables 4.1-4.3): the intrinsics of both cameras, the
// baseline b_{l,r} and, for set-ups that are not ideal, the measured transform ^rT_l (eq. 4.1).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "agarre/vision/intrinsics.hpp"
#include "agarre/vision/pixel.hpp"
#include "agarre/vision/rigid_transform.hpp"

namespace agarre::vision {

// Frames: each camera's frame has its origin at the optical centre, Z along the optical axis
// (forward), X along u and Y along v (§4.1.1). In the ideal head the optical axes are parallel and
// the right camera sits b_{l,r} along +X of the left one: ^r x_l = {-b, 0, 0, 0, 0, 0} (eqs. 4.3-4.5).
struct StereoHead {
  CameraIntrinsics left;
  CameraIntrinsics right;
  double baseline_m = 0.0;  // b_{l,r} (table 4.2)
  // ^rT_l as calibrated (e.g. OpenCV's stereoCalibrate R, T), when known. Reconstruction does not
  // use it (eqs. 4.6-4.8 assume the ideal head); transfer() and project_stereo() do.
  std::optional<RigidTransform> right_from_left;

  const CameraIntrinsics& camera(CameraSide side) const { return side == CameraSide::left ? left : right; }

  // ^rT_l: right_from_left when given, else the ideal translation of eqs. 4.4-4.5.
  RigidTransform right_from_left_or_ideal() const;
  // ^{to}T_{from} between the two camera frames.
  RigidTransform camera_from_camera(CameraSide to, CameraSide from) const;
  // P in the frame of camera `to` for P in the frame of camera `from`.
  Eigen::Vector3d transfer(const Eigen::Vector3d& point_m, CameraSide from, CameraSide to) const;

  // Sentences naming what makes the model unusable (degenerate intrinsics, non-positive baseline,
  // different image sizes, a right camera that is not on the right); empty when usable.
  std::vector<std::string> problems() const;
  // What the model tolerates but the thesis's assumptions do not hold for: focal lengths that
  // differ between the cameras, a measured ^rT_l with a rotation or an offset off the X axis, or
  // whose length differs from the baseline.
  std::vector<std::string> warnings() const;
};

// Tolerances of StereoHead::warnings().
inline constexpr double kFocalLengthMismatchWarning = 0.01;       // relative difference of fx or fy
inline constexpr double kBaselineMismatchWarning = 0.01;          // relative |t| vs b_{l,r}
inline constexpr double kAxisMisalignmentWarningRad = 0.0174533;  // 1 degree

}  // namespace agarre::vision
