// The object's bounding box aligned with the grasp line, in both images and in 3D (thesis
// algorithm 6.3, second block): the inclination of the grasp line averaged over the images,
// the object rotated by -α, its extent in u and v, the corners rotated back and reconstructed.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "agarre/control/visual_features.hpp"
#include "agarre/vision/pixel.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::control {

// The current view of a grasp: its points in both images and the object's contour in each.
struct GraspView {
  StereoPixel g1;  // p_g1 in the left and right images
  StereoPixel g2;  // p_g2
  std::span<const cv::Point2d> left_contour;   // the object's external contour, left image (u, v) px
  std::span<const cv::Point2d> right_contour;  // and right image
};

struct GraspAlignedBox {
  double inclination_rad = 0.0;  // α = (α_l + α_r) / 2, the grasp line's angle from +u, v down
  // Corners in each image: [0] (u'min, v'min), [1] (u'max, v'min), [2] (u'max, v'max),
  // [3] (u'min, v'max) in the frame turned by α, where +u' runs from grasp point 1 to 2. The
  // same index is the same corner in both images: an estimated correspondence.
  std::array<vision::Pixel, 4> left{};
  std::array<vision::Pixel, 4> right{};
  std::array<Eigen::Vector3d, 4> corners_m{};  // P_bb_i^l reconstructed, left camera frame
};

struct GraspAlignedBoxResult {
  std::optional<GraspAlignedBox> box;
  std::string error;
};

// The grasp points count as object points (they lie on its contour), so the box always holds
// them. A corner may fall off the image when the object is near the border; it is
// reconstructed all the same (eqs. 4.6-4.8 need no image bounds).
GraspAlignedBoxResult grasp_aligned_box(const vision::StereoHead& head, const GraspView& view);

}  // namespace agarre::control
