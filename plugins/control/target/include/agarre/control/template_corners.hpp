// The four corners of the contour of a rectangular template, from its curvature (thesis
// §6.4.5, "corner detection through an analysis of the curvature of the contour", §4.4.2).
#pragma once

#include <array>
#include <optional>
#include <string>

#include <opencv2/core/types.hpp>

#include "agarre/vision/contour.hpp"

namespace agarre::control {

struct CornerParams {
  // k of the k-cosine, as a fraction of the contour's points (at least 3 points).
  double k_fraction = 0.02;
  // A corner turns the contour by at least this much (180° minus the k-cosine angle).
  double min_corner_turn_deg = 45.0;
  // Peaks closer than this fraction of the contour to a stronger one are the same corner.
  double suppression_fraction = 0.08;
  // The extracted contour runs through the centres of the object's boundary pixels, on average
  // half a pixel inside the edge; each side line is moved out by this much (0: keep the contour).
  double edge_offset_px = 0.5;
};

struct TemplateCorners {
  // In contour order (clockwise on the screen), each refined as the intersection of the straight
  // lines fitted to its two sides, moved out to the edge (the k-cosine peak of a rounded pixel
  // corner is off by a pixel or two; the side lines are not).
  std::array<cv::Point2d, 4> corners;
  std::array<double, 4> turn_deg{};  // the curvature peak of each corner
};

struct CornerDetection {
  std::optional<TemplateCorners> corners;
  std::string error;  // "found 3 corners, a rectangle has 4", ...
};

CornerDetection template_corners(const vision::Contour& contour, const CornerParams& params = {});

}  // namespace agarre::control
