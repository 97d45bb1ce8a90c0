// The naive baseline grasp: across the minimum-inertia axis at the centroid. The line through
// the centroid along the maximum-inertia axis (perpendicular to the minimum one) meets the
// external contour; a squeezing gripper closing along it from outside first touches the
// outermost crossings, which are the contacts.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "agarre/baselines/baseline_grasps.hpp"

namespace agarre::baselines {

BaselineResult naive_grasp(const vision::ObjectDescription& object, const grasp::GripperModel& gripper) {
  BaselineResult result;
  if (object.contours.empty() || object.external().points.size() < 3) {
    result.reason = "the object has no external contour";
    return result;
  }
  const std::vector<cv::Point2d>& ring = object.external().points;
  const cv::Point2d c = object.moments.centroid;
  const cv::Point2d d = object.moments.max_inertia_axis;  // unit: perpendicular to the minimum axis
  // Crossings c + s d of every edge; keep the extreme s on each side.
  double s_low = std::numeric_limits<double>::infinity();
  double s_high = -std::numeric_limits<double>::infinity();
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d a = ring[i];
    const cv::Point2d e = ring[(i + 1) % n] - a;
    const double denom = d.x * e.y - d.y * e.x;  // cross(d, e)
    if (std::abs(denom) < 1e-12) continue;       // edge parallel to the line
    const cv::Point2d w = a - c;
    const double t = (w.x * d.y - w.y * d.x) / denom;  // position along the edge, [0, 1]
    if (t < 0.0 || t > 1.0) continue;
    const double s = (w.x * e.y - w.y * e.x) / denom;  // position along the line
    s_low = std::min(s_low, s);
    s_high = std::max(s_high, s);
  }
  if (!(s_high > s_low)) {
    result.reason = "the line across the minimum-inertia axis does not cross the contour twice";
    return result;
  }
  const double opening = s_high - s_low;
  if (opening < gripper.min_opening_px || opening > gripper.max_opening_px) {
    result.reason = "the silhouette is " + std::to_string(static_cast<int>(std::lround(opening))) +
                    " px across the minimum-inertia axis, outside the opening range";
    return result;
  }
  const int i1 = nearest_index(ring, c + s_low * d);
  const int i2 = nearest_index(ring, c + s_high * d);
  if (i1 == i2) {
    result.reason = "both contacts fall on the same contour point";
    return result;
  }
  ContactPair pair;
  pair.first = {0, i1};
  pair.second = {0, i2};
  pair.point1 = ring[static_cast<std::size_t>(i1)];
  pair.point2 = ring[static_cast<std::size_t>(i2)];
  result.pair = pair;
  result.candidates = 1;
  result.reason = "across the minimum-inertia axis, " + std::to_string(static_cast<int>(std::lround(opening))) + " px";
  return result;
}

}  // namespace agarre::baselines
