#include "agarre/tracking/disparity_transfer.hpp"

#include <cmath>
#include <limits>

namespace agarre::tracking {

namespace {

constexpr int kTangentSpan = 3;               // contour points either side for a tangent
constexpr double kSameDirectionCosine = 0.7;  // tangents within about 45°

// The unit tangent of contour `c` at point `i`, from the points kTangentSpan either side.
cv::Point2d tangent(const vision::Contour& c, int i) {
  const int n = c.point_count();
  if (n < 2 * kTangentSpan + 1) return {0.0, 0.0};  // too short to tell a direction: matches nothing
  const cv::Point2d d = c.points[static_cast<std::size_t>((i + kTangentSpan) % n)] -
                        c.points[static_cast<std::size_t>((i - kTangentSpan + n) % n)];
  const double length = std::hypot(d.x, d.y);
  return length > 0.0 ? d / length : cv::Point2d(0.0, 0.0);
}

// The contour point of `object` nearest to `target` (within max_shift_px) whose tangent runs
// the way `direction` does: the same edge of the object, not the other side of a thin part.
std::optional<vision::LocationCoord> nearest_alike(const vision::ObjectDescription& object, cv::Point2d target,
                                                   cv::Point2d direction, double max_shift_px) {
  std::optional<vision::LocationCoord> best;
  double best_distance = max_shift_px;
  for (int c = 0; c < static_cast<int>(object.contours.size()); ++c) {
    const vision::Contour& contour = object.contours[static_cast<std::size_t>(c)];
    for (int i = 0; i < contour.point_count(); ++i) {
      const cv::Point2d& p = contour.points[static_cast<std::size_t>(i)];
      const double d = std::hypot(p.x - target.x, p.y - target.y);
      if (d > best_distance) continue;
      if (tangent(contour, i).dot(direction) < kSameDirectionCosine) continue;
      best_distance = d;
      best = vision::LocationCoord{c, i};
    }
  }
  return best;
}

}  // namespace

std::optional<std::pair<vision::LocationCoord, vision::LocationCoord>> disparity_locations(
    const grasp::GraspDescription& reference, const vision::ObjectDescription& other, double max_shift_px) {
  const vision::ObjectDescription& from = reference.object();
  if (from.contours.empty() || other.contours.empty()) return std::nullopt;
  const cv::Point2d shift = other.moments.centroid - from.moments.centroid;
  const auto direction = [&](vision::LocationCoord at) {
    return tangent(from.contours[static_cast<std::size_t>(at.contour)], at.point);
  };
  const auto first = nearest_alike(other, reference.point1() + shift, direction(reference.location1()), max_shift_px);
  const auto second = nearest_alike(other, reference.point2() + shift, direction(reference.location2()), max_shift_px);
  if (!first || !second || *first == *second) return std::nullopt;
  return std::pair{*first, *second};
}

}  // namespace agarre::tracking
