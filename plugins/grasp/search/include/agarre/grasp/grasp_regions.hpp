// Grasp regions (thesis §5.2.7 step 1, figures 5.3 and 5.4): runs of consecutive contour points
// flat enough for a fingertip, limited in size by the curvature accumulated along the run.
#pragma once

#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/grasp/curvature.hpp"
#include "agarre/vision/contour.hpp"

namespace agarre::grasp {

struct GraspRegion {
  int contour = 0;  // C of its points
  int first = 0;    // P of its first point; the region runs clockwise, wrapping at the end
  int count = 0;    // number of points
  int centre = 0;   // P of its middle point
  cv::Point2d inward_normal;  // unit mean of its points' normals
  double turn_deg = 0.0;      // spread of its points' normal directions

  // P of the j-th point, 0 <= j < count, on a contour of n points.
  int point(int j, int n) const { return (first + j) % n; }
};

// Extent of a region's points along an axis: min and max of p . axis.
struct Extent {
  double low = 0.0;
  double high = 0.0;
  bool overlaps(const Extent& other) const { return low <= other.high && other.low <= high; }
};
// `points` are those of the region's contour. Precondition: region.count >= 1.
Extent region_extent(const GraspRegion& region, const std::vector<cv::Point2d>& points, cv::Point2d axis);

struct RegionParams {
  double alpha_deg = 160.0;  // a point is flat when its angle is >= alpha (curvature below α)
  // A region ends when the directions of its normals spread over more than this (figure 5.4).
  double max_turn_deg = 20.0;
  int min_points = 5;  // shorter runs leave no tolerance to place a finger
};

// Appends the regions of one contour; `geometry` is contour_geometry() of it.
void extract_regions(int contour_index, std::span<const PointGeometry> geometry, const RegionParams& params,
                     std::vector<GraspRegion>& out);

}  // namespace agarre::grasp
