// The point of an object that faces a grasp region across the object (a departure from thesis
// §5.2.7, docs/grasp-search.md "Corner contacts"). A flat fingertip closing along a region's
// inward normal meets the object first at its external contour's point farthest along that
// normal: a corner, or the top of a rounded end. The fingertip's face then pushes along the grasp
// line whatever the contour's direction there, so the pair is a squeezing grasp when the line
// from that point along the normal meets the region. A triangle, which has no two opposed sides,
// is grasped this way: a side against the opposite corner.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/grasp/grasp_regions.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp {

// The external contour cut into runs of consecutive points, each bounded by a circle, so that the
// points farthest along a direction are found by looking into the few runs that can hold them:
// about sqrt(n) work per direction instead of n (the search asks once per grasp region).
class ContourSupport {
 public:
  explicit ContourSupport(const std::vector<cv::Point2d>& points);
  // The largest p . direction over the points (-infinity without points).
  double max_projection(cv::Point2d direction) const;
  // Calls visit(i) for every point i, in increasing order, with points[i] . direction >= threshold.
  template <class Visit>
  void for_each_beyond(cv::Point2d direction, double threshold, Visit&& visit) const {
    for (const Run& run : runs_) {
      if (run.centre.dot(direction) + run.radius < threshold) continue;
      for (int i = run.first; i < run.end; ++i)
        if (points_[static_cast<std::size_t>(i)].dot(direction) >= threshold) visit(i);
    }
  }

 private:
  struct Run {
    int first = 0, end = 0;  // points [first, end)
    cv::Point2d centre;
    double radius = 0.0;     // every point of the run within it of the centre
  };
  const std::vector<cv::Point2d>& points_;
  std::vector<Run> runs_;
};

// P (on the external contour) of the point facing `region`, or nullopt when the region is on a
// hole, the point is on the region itself, or the line from it along the region's normal passes
// beside the region. Among points equally far (a side parallel to the region), the one nearest
// to the centroid's line along the normal. `support` is of the object's external contour.
std::optional<int> facing_point(const vision::ObjectDescription& object, const GraspRegion& region,
                                const ContourSupport& support);
// The same, building the support for this one call.
std::optional<int> facing_point(const vision::ObjectDescription& object, const GraspRegion& region);

}  // namespace agarre::grasp
