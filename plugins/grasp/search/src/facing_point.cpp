#include "agarre/grasp/facing_point.hpp"

#include <cmath>

namespace agarre::grasp {

std::optional<int> facing_point(const vision::ObjectDescription& object, const GraspRegion& region) {
  if (region.contour != 0 || object.contours.empty()) return std::nullopt;
  const std::vector<cv::Point2d>& points = object.external().points;
  const int n = static_cast<int>(points.size());
  if (n == 0 || region.count < 1) return std::nullopt;
  const cv::Point2d normal = region.inward_normal;
  const cv::Point2d across(-normal.y, normal.x);
  // Points within half a pixel of the farthest are equally far: the one nearest the centroid's line.
  double farthest = points[0].dot(normal);
  for (const cv::Point2d& p : points) farthest = std::max(farthest, p.dot(normal));
  const double centroid_across = object.moments.centroid.dot(across);
  int best = -1;
  double best_offset = 0.0;
  for (int i = 0; i < n; ++i) {
    if (points[i].dot(normal) < farthest - 0.5) continue;
    const double offset = std::abs(points[i].dot(across) - centroid_across);
    if (best < 0 || offset < best_offset) {
      best = i;
      best_offset = offset;
    }
  }
  const int into_region = (best - region.first + n) % n;
  if (into_region < region.count) return std::nullopt;
  const Extent extent = region_extent(region, points, across);
  const double at = points[best].dot(across);
  if (at < extent.low || at > extent.high) return std::nullopt;
  return best;
}

}  // namespace agarre::grasp
