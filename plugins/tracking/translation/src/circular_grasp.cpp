#include "agarre/tracking/circular_grasp.hpp"

#include <algorithm>
#include <cmath>

#include "agarre/tracking/contour_snapping.hpp"

namespace agarre::tracking {

bool is_circular(const vision::ObjectDescription& object, double tolerance) {
  if (object.contours.empty() || object.external().point_count() < 16) return false;
  const cv::Point2d c = object.moments.centroid;
  double sum = 0.0, low = 1e300, high = 0.0;
  for (const cv::Point2d& p : object.external().points) {
    const double r = std::hypot(p.x - c.x, p.y - c.y);
    sum += r;
    low = std::min(low, r);
    high = std::max(high, r);
  }
  const double mean = sum / object.external().point_count();
  return mean > 0.0 && high - mean <= tolerance * mean && mean - low <= tolerance * mean;
}

std::optional<grasp::GraspDescription> diameter_grasp(const grasp::GraspDescription& grasp, double angle_rad) {
  const vision::ObjectDescription& object = grasp.object();
  const cv::Point2d c = object.moments.centroid;
  const double radius = 0.5 * std::hypot(grasp.point2().x - grasp.point1().x, grasp.point2().y - grasp.point1().y);
  cv::Point2d direction(std::cos(angle_rad), std::sin(angle_rad));
  if ((grasp.point1() - c).dot(direction) < 0.0) direction = -direction;  // point 1 stays on its side
  const auto locations = snap_grasp_line(object, c + radius * direction, c - radius * direction);
  if (!locations) return std::nullopt;
  return grasp::GraspDescription::from_location(object, grasp.gripper(), locations->first, locations->second);
}

}  // namespace agarre::tracking
