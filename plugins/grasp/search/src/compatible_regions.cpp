#include "agarre/grasp/compatible_regions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>
#include <utility>
#include <vector>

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
  // The regions by the angle of their normal: the partners of a region lie in the window of
  // angles opposite its own, found by binary search, instead of trying every pair. The window is
  // a little wider than condition 1, which is then tested exactly as before.
  std::vector<double> angle(static_cast<std::size_t>(count));
  std::vector<std::pair<double, int>> by_angle(static_cast<std::size_t>(count));
  for (int r = 0; r < count; ++r) {
    angle[r] = std::atan2(regions[r].inward_normal.y, regions[r].inward_normal.x);
    by_angle[static_cast<std::size_t>(r)] = {angle[r], r};
  }
  std::sort(by_angle.begin(), by_angle.end());
  const double half_window = 2.0 * beta_deg * std::numbers::pi / 180.0 + 1e-6;
  const std::size_t first_pair = out.size();
  const auto try_pair = [&](int a, int b) {
    const GraspRegion& ra = regions[a];
    const GraspRegion& rb = regions[b];
    if (ra.inward_normal.dot(rb.inward_normal) > max_dot) return;
    const cv::Point2d a_to_b =
        object.contours[rb.contour].points[rb.centre] - object.contours[ra.contour].points[ra.centre];
    const double towards_b = ra.inward_normal.dot(a_to_b);
    const double towards_a = -rb.inward_normal.dot(a_to_b);
    GraspType type;
    if (towards_b > 0.0 && towards_a > 0.0)
      type = GraspType::squeezing;
    else if (towards_b < 0.0 && towards_a < 0.0)
      type = GraspType::expansion;
    else
      return;
    if (!sweeps_onto(object, ra, rb, tan_beta) || !sweeps_onto(object, rb, ra, tan_beta)) return;
    out.push_back({a, b, type});
  };
  for (int a = 0; a < count; ++a) {
    const double opposite = angle[a] + std::numbers::pi;
    // The window [opposite - w, opposite + w], in up to two pieces of (-pi, pi].
    for (const double shift : {-2.0 * std::numbers::pi, 0.0, 2.0 * std::numbers::pi}) {
      const double low = opposite - half_window + shift, high = opposite + half_window + shift;
      if (high < -std::numbers::pi - 1e-9 || low > std::numbers::pi + 1e-9) continue;
      auto it = std::lower_bound(by_angle.begin(), by_angle.end(), std::make_pair(low, -1));
      for (; it != by_angle.end() && it->first <= high; ++it)
        if (it->second > a) try_pair(a, it->second);
    }
  }
  // The pairs in the order of the regions, as the exhaustive loop gave them.
  std::sort(out.begin() + static_cast<long>(first_pair), out.end(),
            [](const RegionPair& x, const RegionPair& y) { return std::tie(x.first, x.second) < std::tie(y.first, y.second); });
}

}  // namespace agarre::grasp
