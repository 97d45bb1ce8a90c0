#include "agarre/grasp/grasp_regions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agarre::grasp {

namespace {

double signed_turn_deg(cv::Point2d from, cv::Point2d to) {
  return std::atan2(from.x * to.y - from.y * to.x, from.dot(to)) * 180.0 / std::numbers::pi;
}

// The run being grown. The normals' direction is followed as a signed angle accumulated point
// to point, so pixel noise cancels out along a straight edge instead of adding up.
class RegionBuilder {
 public:
  RegionBuilder(int contour, int n, const RegionParams& params, std::vector<GraspRegion>& out)
      : contour_(contour), n_(n), params_(params), out_(out) {}

  void add(int index, const PointGeometry& g) {
    if (count_ > 0) {
      const double turn = accumulated_ + signed_turn_deg(last_normal_, g.inward_normal);
      if (std::max(max_turn_, turn) - std::min(min_turn_, turn) > params_.max_turn_deg) {
        close();
      } else {
        accumulated_ = turn;
        min_turn_ = std::min(min_turn_, turn);
        max_turn_ = std::max(max_turn_, turn);
      }
    }
    if (count_ == 0) first_ = index;
    ++count_;
    normal_sum_ += g.inward_normal;
    last_normal_ = g.inward_normal;
  }

  void close() {
    const double length = std::hypot(normal_sum_.x, normal_sum_.y);
    if (count_ >= params_.min_points && length > 1e-9) {
      GraspRegion region;
      region.contour = contour_;
      region.first = first_;
      region.count = count_;
      region.centre = (first_ + count_ / 2) % n_;
      region.inward_normal = normal_sum_ / length;
      region.turn_deg = max_turn_ - min_turn_;
      out_.push_back(region);
    }
    count_ = 0;
    normal_sum_ = {};
    accumulated_ = min_turn_ = max_turn_ = 0.0;
  }

 private:
  int contour_, n_;
  const RegionParams& params_;
  std::vector<GraspRegion>& out_;
  int first_ = 0;
  int count_ = 0;
  cv::Point2d normal_sum_, last_normal_;
  double accumulated_ = 0.0, min_turn_ = 0.0, max_turn_ = 0.0;
};

}  // namespace

Extent region_extent(const GraspRegion& region, const std::vector<cv::Point2d>& points, cv::Point2d axis) {
  const int n = static_cast<int>(points.size());
  Extent extent{points[region.point(0, n)].dot(axis), points[region.point(0, n)].dot(axis)};
  for (int j = 1; j < region.count; ++j) {
    const double x = points[region.point(j, n)].dot(axis);
    extent.low = std::min(extent.low, x);
    extent.high = std::max(extent.high, x);
  }
  return extent;
}

void extract_regions(int contour_index, std::span<const PointGeometry> geometry, const RegionParams& params,
                     std::vector<GraspRegion>& out) {
  const int n = static_cast<int>(geometry.size());
  if (n == 0) return;
  const auto flat = [&](int i) { return geometry[i].valid && geometry[i].angle_deg >= params.alpha_deg; };
  // Start right after a point that is not flat, so that no run is cut by the wrap-around; a
  // contour flat everywhere (a disk) starts at P = 0 and is cut by the turn limit alone.
  int start = 0;
  for (int i = 0; i < n; ++i) {
    if (!flat(i)) {
      start = (i + 1) % n;
      break;
    }
  }
  RegionBuilder builder(contour_index, n, params, out);
  for (int j = 0; j < n; ++j) {
    const int i = (start + j) % n;
    if (flat(i))
      builder.add(i, geometry[i]);
    else
      builder.close();
  }
  builder.close();
}

}  // namespace agarre::grasp
