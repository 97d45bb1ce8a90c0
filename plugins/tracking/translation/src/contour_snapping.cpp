#include "agarre/tracking/contour_snapping.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "agarre/grasp/grasp_description.hpp"

namespace agarre::tracking {

namespace {

double cross(cv::Point2d a, cv::Point2d b) { return a.x * b.y - a.y * b.x; }

double squared(cv::Point2d d) { return d.dot(d); }

}  // namespace

void line_crossings(const vision::ObjectDescription& object, cv::Point2d origin, cv::Point2d direction,
                    std::vector<ContourCrossing>& out) {
  for (int c = 0; c < static_cast<int>(object.contours.size()); ++c) {
    const auto& points = object.contours[static_cast<std::size_t>(c)].points;
    const int n = static_cast<int>(points.size());
    for (int i = 0; i < n; ++i) {
      const cv::Point2d a = points[static_cast<std::size_t>(i)];
      const cv::Point2d b = points[static_cast<std::size_t>((i + 1) % n)];
      const double side_a = cross(direction, a - origin);
      const double side_b = cross(direction, b - origin);
      // Half-open on b so that a line through a vertex counts once.
      if ((side_a > 0.0) == (side_b > 0.0) && side_a != 0.0) continue;
      if (side_a == side_b) continue;  // the segment lies on the line: its ends are crossings of their neighbours
      const double t = side_a / (side_a - side_b);
      if (t >= 1.0) continue;
      ContourCrossing crossing;
      crossing.point = a + t * (b - a);
      crossing.location = {c, t <= 0.5 ? i : (i + 1) % n};
      out.push_back(crossing);
    }
  }
}

std::optional<std::pair<vision::LocationCoord, vision::LocationCoord>> snap_grasp_line(
    const vision::ObjectDescription& object, cv::Point2d p1, cv::Point2d p2) {
  const cv::Point2d line = p2 - p1;
  if (!(std::hypot(line.x, line.y) > 1e-9)) return std::nullopt;
  thread_local std::vector<ContourCrossing> crossings;
  crossings.clear();
  line_crossings(object, p1, line, crossings);
  std::optional<vision::LocationCoord> first, second;
  if (crossings.size() >= 2) {
    std::size_t best1 = 0;
    for (std::size_t i = 1; i < crossings.size(); ++i)
      if (squared(crossings[i].point - p1) < squared(crossings[best1].point - p1)) best1 = i;
    double best2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < crossings.size(); ++i) {
      const double d = squared(crossings[i].point - p2);
      if (i != best1 && d < best2) {
        best2 = d;
        second = crossings[i].location;
      }
    }
    first = crossings[best1].location;
  } else {
    first = grasp::nearest_contour_point(object, p1);
    second = grasp::nearest_contour_point(object, p2);
  }
  if (!first || !second || *first == *second) return std::nullopt;
  return std::pair{*first, *second};
}

}  // namespace agarre::tracking
