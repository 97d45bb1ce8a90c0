#include "agarre/grasp/curvature.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agarre::grasp {

namespace {

constexpr double degenerate_length_px = 1e-9;

int wrap(int index, int n) { return ((index % n) + n) % n; }

// Mean of the k points before (direction -1) or after (+1) point i.
cv::Point2d neighbour_average(const vision::Contour& contour, int i, int k, int direction) {
  const int n = contour.point_count();
  cv::Point2d sum;
  for (int j = 1; j <= k; ++j) sum += contour.points[wrap(i + direction * j, n)];
  return sum / static_cast<double>(k);
}

}  // namespace

PointGeometry point_geometry(const vision::Contour& contour, int index, int k, CurvatureMeasure measure) {
  const int n = contour.point_count();
  const cv::Point2d& p = contour.points[index];
  const cv::Point2d before = measure == CurvatureMeasure::k_torsion ? neighbour_average(contour, index, k, -1)
                                                                     : contour.points[wrap(index - k, n)];
  const cv::Point2d after = measure == CurvatureMeasure::k_torsion ? neighbour_average(contour, index, k, +1)
                                                                    : contour.points[wrap(index + k, n)];
  const cv::Point2d to_before = before - p;
  const cv::Point2d to_after = after - p;
  const cv::Point2d tangent = after - before;
  const double lb = std::hypot(to_before.x, to_before.y);
  const double la = std::hypot(to_after.x, to_after.y);
  const double lt = std::hypot(tangent.x, tangent.y);
  PointGeometry g;
  if (lb < degenerate_length_px || la < degenerate_length_px || lt < degenerate_length_px) return g;
  const double cosine = std::clamp(to_before.dot(to_after) / (lb * la), -1.0, 1.0);
  g.angle_deg = std::acos(cosine) * 180.0 / std::numbers::pi;
  const cv::Point2d t = tangent / lt;
  // Clockwise on the screen (v down): the right of the way is (-t_v, t_u). The object is on the
  // right along an external contour and on the left along a hole.
  g.inward_normal = contour.internal ? cv::Point2d(t.y, -t.x) : cv::Point2d(-t.y, t.x);
  g.valid = true;
  return g;
}

void contour_geometry(const vision::Contour& contour, int k, CurvatureMeasure measure,
                      std::vector<PointGeometry>& out) {
  out.clear();
  if (k < 1 || contour.point_count() < min_points_for_k(k)) return;
  out.resize(contour.points.size());
  for (int i = 0; i < contour.point_count(); ++i) out[i] = point_geometry(contour, i, k, measure);
}

}  // namespace agarre::grasp
