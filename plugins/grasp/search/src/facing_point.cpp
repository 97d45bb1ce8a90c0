#include "agarre/grasp/facing_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agarre::grasp {

ContourSupport::ContourSupport(const std::vector<cv::Point2d>& points) : points_(points) {
  const int n = static_cast<int>(points.size());
  const int length = std::max(8, static_cast<int>(std::sqrt(static_cast<double>(n))));
  for (int first = 0; first < n; first += length) {
    Run run{first, std::min(n, first + length), {}, 0.0};
    for (int i = run.first; i < run.end; ++i) run.centre += points[static_cast<std::size_t>(i)];
    run.centre /= static_cast<double>(run.end - run.first);
    for (int i = run.first; i < run.end; ++i)
      run.radius = std::max(run.radius, cv::norm(points[static_cast<std::size_t>(i)] - run.centre));
    runs_.push_back(run);
  }
}

double ContourSupport::max_projection(cv::Point2d direction) const {
  // A lower bound from the run that reaches farthest, then only the runs that may pass it.
  double best = -std::numeric_limits<double>::infinity();
  for (const Run& run : runs_) best = std::max(best, run.centre.dot(direction) - run.radius);
  for (const Run& run : runs_) {
    if (run.centre.dot(direction) + run.radius < best) continue;
    for (int i = run.first; i < run.end; ++i) best = std::max(best, points_[static_cast<std::size_t>(i)].dot(direction));
  }
  return best;
}

std::optional<int> facing_point(const vision::ObjectDescription& object, const GraspRegion& region) {
  if (object.contours.empty()) return std::nullopt;
  return facing_point(object, region, ContourSupport(object.external().points));
}

std::optional<int> facing_point(const vision::ObjectDescription& object, const GraspRegion& region,
                                const ContourSupport& support) {
  if (region.contour != 0 || object.contours.empty()) return std::nullopt;
  const std::vector<cv::Point2d>& points = object.external().points;
  const int n = static_cast<int>(points.size());
  if (n == 0 || region.count < 1) return std::nullopt;
  const cv::Point2d normal = region.inward_normal;
  const cv::Point2d across(-normal.y, normal.x);
  // Points within half a pixel of the farthest are equally far: the one nearest the centroid's line.
  const double farthest = support.max_projection(normal);
  const double centroid_across = object.moments.centroid.dot(across);
  int best = -1;
  double best_offset = 0.0;
  support.for_each_beyond(normal, farthest - 0.5, [&](int i) {
    const double offset = std::abs(points[static_cast<std::size_t>(i)].dot(across) - centroid_across);
    if (best < 0 || offset < best_offset) {
      best = i;
      best_offset = offset;
    }
  });
  if (best < 0) return std::nullopt;
  const int into_region = (best - region.first + n) % n;
  if (into_region < region.count) return std::nullopt;
  const Extent extent = region_extent(region, points, across);
  const double at = points[static_cast<std::size_t>(best)].dot(across);
  if (at < extent.low || at > extent.high) return std::nullopt;
  return best;
}

}  // namespace agarre::grasp
