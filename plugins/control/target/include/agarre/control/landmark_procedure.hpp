// The off-line computation of the landmark segment (thesis §6.4.5, algorithm 6.1): from a left
// and a right image of a rectangular template, the template's contour in each image, its four
// corners from curvature, and the side closest to the given image border; its two corners are
// the extrema of the landmark segment.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

#include "agarre/control/landmark_segment.hpp"
#include "agarre/control/template_corners.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::control {

struct LandmarkProcedureParams {
  CornerParams corners;
};

struct LandmarkProcedureResult {
  std::optional<LandmarkImage> landmark;    // what the landmark file stores
  std::optional<LandmarkSegment> segment;   // its 3D model in the left camera frame
  std::array<std::array<cv::Point2d, 4>, 2> corners{};  // the template's corners, [0] left, [1] right
  std::string error;  // why not: names the image and what was found
};

// `left` and `right`: 8-bit grey or BGR images of the template (dark or light on a uniform
// background, Otsu threshold, the largest object). The extrema are ordered along the border
// (left to right for the top and bottom borders, top to bottom for the side ones), the same in
// both images, so that they are stereo correspondences.
LandmarkProcedureResult learn_landmark(const cv::Mat& left, const cv::Mat& right, const vision::StereoHead& head,
                                       ImageBorder finger_border, const LandmarkProcedureParams& params = {});

}  // namespace agarre::control
