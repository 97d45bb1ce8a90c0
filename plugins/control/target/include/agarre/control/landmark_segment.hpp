// The landmark segment (thesis §6.4.1, figure 6.1): its description in both images, as the
// landmark file stores it and the target generator takes it, and its 3D model in the frame of
// either camera, recovered with the calibration.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "agarre/control/image_border.hpp"
#include "agarre/vision/pixel.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::control {

// {p_ln1^c, p_ln2^c} in each image (§6.4.1), and the image border the fingers are next to,
// which tells the free-space side (the side of the segment away from that border).
struct LandmarkImage {
  std::array<vision::Pixel, 2> left;   // p_ln1^l, p_ln2^l
  std::array<vision::Pixel, 2> right;  // p_ln1^r, p_ln2^r
  ImageBorder finger_border = ImageBorder::bottom;
  friend bool operator==(const LandmarkImage&, const LandmarkImage&) = default;
};

// Figure 6.1, in the frame of camera c. The segment lies on a plane parallel to the image
// planes (Z constant, the target depth), so direction and normal are (Vx, Vy, 0).
struct LandmarkSegment {
  Eigen::Vector3d p1_m = Eigen::Vector3d::Zero();      // P_ln1^c
  Eigen::Vector3d p2_m = Eigen::Vector3d::Zero();      // P_ln2^c
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // P_lnc^c
  double length_m = 0.0;                               // d_ln1,2
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // V_ln^c, from P_ln1 to P_ln2
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();     // V_lnn^c, towards the free-space subplane
  double depth_m() const { return centre_m.z(); }
  // +1 when the normal is the direction turned +90° about the camera's Z axis, -1 otherwise:
  // the handedness the target models must keep so that they rotate the object, never mirror it.
  int handedness() const;
};

struct LandmarkRecovery {
  std::optional<LandmarkSegment> segment;
  std::string error;  // why not, when there is no segment
};

// Reconstructs both extrema (eqs. 4.6-4.8) in the frame of camera `frame`, puts them at their mean
// depth (the model's plane parallel to the image planes; the two reconstructions differ only by
// noise) and derives centre, length, direction and the normal pointing away from the finger
// border. Fails on points that do not reconstruct, coincident extrema, or a segment
// perpendicular to the finger border (no side is then closer to the fingers).
LandmarkRecovery recover_landmark(const vision::StereoHead& head, const LandmarkImage& landmark, vision::CameraSide frame);

}  // namespace agarre::control
