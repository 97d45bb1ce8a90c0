// Where the normal to the spline at a point meets the reference contour (thesis §4.4.2,
// refinement step): the correspondence p_c of a spline point p_s.
#pragma once

#include <span>

#include <opencv2/core/types.hpp>

#include "agarre/tracking/polyline_index.hpp"

namespace agarre::tracking {

struct NormalCorrespondence {
  bool found = false;
  double signed_distance = 0.0;  // lambda: p_c = p_s + lambda * normal
  int contour_index = 0;         // the contour point nearer to p_c on its segment
  cv::Point2d point;
};

// The intersection of the line origin + lambda * normal with the closed polyline of `contour`
// (indexed) nearest to the origin, within |lambda| <= range.
NormalCorrespondence intersect_normal(const PolylineIndex& contour, cv::Point2d origin, cv::Point2d normal,
                                      double range);

// Parameters (lambda, mu) where the lines a + lambda * na and b + mu * nb meet; false when parallel.
bool intersect_lines(cv::Point2d a, cv::Point2d na, cv::Point2d b, cv::Point2d nb, double& lambda, double& mu);

}  // namespace agarre::tracking
