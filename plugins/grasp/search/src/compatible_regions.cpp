#include "agarre/grasp/compatible_regions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agarre::grasp {

namespace {

// Region `from` swept along its normal meets region `to`: their extents across `from`'s normal
// overlap. The sweep is widened into the friction cone (half-angle beta): over the distance d
// between the regions along the normal, by d tan(beta) on each side, so that short regions
// slightly offset sideways, whose best grasp line is oblique by less than beta, still face
// each other (the strip of the thesis would reject them).
bool sweeps_onto(const vision::ObjectDescription& object, const GraspRegion& from, const GraspRegion& to,
                 double tan_beta) {
  const cv::Point2d across(-from.inward_normal.y, from.inward_normal.x);
  Extent swept = region_extent(from, object.contours[from.contour].points, across);
  const cv::Point2d between = object.contours[to.contour].points[to.centre] - object.contours[from.contour].points[from.centre];
  const double widening = std::abs(between.dot(from.inward_normal)) * tan_beta;
  swept.low -= widening;
  swept.high += widening;
  return swept.overlaps(region_extent(to, object.contours[to.contour].points, across));
}

}  // namespace

void compatible_pairs(const vision::ObjectDescription& object, std::span<const GraspRegion> regions,
                      double beta_deg, std::vector<RegionPair>& out) {
  // Condition 1: angle(n_a, n_b) in [pi - 2 beta, pi], i.e. n_a . n_b <= cos(pi - 2 beta).
  const double max_dot = -std::cos(2.0 * beta_deg * std::numbers::pi / 180.0);
  const double tan_beta = std::tan(beta_deg * std::numbers::pi / 180.0);
  const int count = static_cast<int>(regions.size());
  for (int a = 0; a < count; ++a) {
    const GraspRegion& ra = regions[a];
    const cv::Point2d ca = object.contours[ra.contour].points[ra.centre];
    for (int b = a + 1; b < count; ++b) {
      const GraspRegion& rb = regions[b];
      if (ra.inward_normal.dot(rb.inward_normal) > max_dot) continue;
      const cv::Point2d a_to_b = object.contours[rb.contour].points[rb.centre] - ca;
      const double towards_b = ra.inward_normal.dot(a_to_b);
      const double towards_a = -rb.inward_normal.dot(a_to_b);
      GraspType type;
      if (towards_b > 0.0 && towards_a > 0.0)
        type = GraspType::squeezing;
      else if (towards_b < 0.0 && towards_a < 0.0)
        type = GraspType::expansion;
      else
        continue;
      if (!sweeps_onto(object, ra, rb, tan_beta) || !sweeps_onto(object, rb, ra, tan_beta)) continue;
      out.push_back({a, b, type});
    }
  }
}

}  // namespace agarre::grasp
