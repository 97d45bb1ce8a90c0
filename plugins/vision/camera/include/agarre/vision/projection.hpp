// Perspective projection of a 3D point onto the image of a camera (thesis eqs. 4.14-4.15).
#pragma once

#include <Eigen/Core>

#include "agarre/vision/intrinsics.hpp"
#include "agarre/vision/pixel.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::vision {

enum class ProjectionStatus {
  ok,                // in front of the camera and on the image
  outside_image,     // in front of the camera, off the image: the pixel is still meaningful
  behind_camera,     // Z <= 0: no image point
  non_finite_input,  // the point has NaN or infinite coordinates
};
const char* to_string(ProjectionStatus status);

struct Projection {
  ProjectionStatus status = ProjectionStatus::non_finite_input;
  Pixel pixel;  // set for ok and outside_image

  bool ok() const { return status == ProjectionStatus::ok; }
  bool has_pixel() const { return status == ProjectionStatus::ok || status == ProjectionStatus::outside_image; }
};

// u = u0 + F_u X / (d_u Z),  v = v0 + F_v Y / (d_v Z), for P = (X, Y, Z) in the camera's frame.
Projection project(const CameraIntrinsics& camera, const Eigen::Vector3d& point_in_camera_m);

struct StereoProjection {
  Projection left;
  Projection right;
  bool ok() const { return left.ok() && right.ok(); }
};

// Projects P, given in the frame of camera `frame`, onto both images; the other camera's
// coordinates come from StereoHead::transfer (the ideal head of eq. 4.5 unless ^rT_l is given).
StereoProjection project_stereo(const StereoHead& head, const Eigen::Vector3d& point_m, CameraSide frame);

}  // namespace agarre::vision
