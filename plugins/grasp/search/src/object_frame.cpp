#include "agarre/grasp/object_frame.hpp"

#include <cmath>

namespace agarre::grasp {

namespace {

// Integral of x'^3 over the polygon's interior, x' = (p - c) . d, by Green's theorem in the
// frame (x', y') = (d . q, d_perp . q), q = p - c, d_perp = d turned +90 deg (a proper rotation,
// so a positive shoelace sum stays positive): integral of x'^3 dA = contour integral of
// x'^4 / 4 dy'. On a segment, exactly dy' / 20 * sum_j x0^(4-j) x1^j.
double polygon_third_moment(const std::vector<cv::Point2d>& points, cv::Point2d c, cv::Point2d d) {
  const cv::Point2d d_perp(-d.y, d.x);
  const std::size_t n = points.size();
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d q0 = points[i] - c;
    const cv::Point2d q1 = points[(i + 1) % n] - c;
    const double x0 = q0.dot(d), x1 = q1.dot(d);
    const double dy = q1.dot(d_perp) - q0.dot(d_perp);
    const double x0_2 = x0 * x0, x1_2 = x1 * x1;
    sum += dy * (x0_2 * x0_2 + x0_2 * x0 * x1 + x0_2 * x1_2 + x0 * x1_2 * x1 + x1_2 * x1_2);
  }
  return sum / 20.0;
}

}  // namespace

double third_moment_along(const vision::ObjectDescription& object, cv::Point2d centroid, cv::Point2d direction) {
  double moment = 0.0;
  for (const vision::Contour& contour : object.contours) {
    // Every contour has a positive shoelace sum (clockwise on the screen); holes are removed.
    const double m = polygon_third_moment(contour.points, centroid, direction);
    moment += contour.internal ? -m : m;
  }
  return moment;
}

ObjectFrame object_frame(const vision::ObjectDescription& object, double min_skewness) {
  const vision::SilhouetteMoments& m = object.moments;
  ObjectFrame frame;
  frame.centroid = m.centroid;
  frame.min_axis = m.min_inertia_axis;
  frame.scale_px = std::sqrt(std::max(m.area_px2, 1.0));
  if (m.axes_defined && m.area_px2 > 0.0 && m.inertia_max > 0.0) {
    const double sigma = std::sqrt(m.inertia_max / m.area_px2);  // spread along Imin
    const double skewness = third_moment_along(object, m.centroid, m.min_inertia_axis) /
                            (m.area_px2 * sigma * sigma * sigma);
    if (std::isfinite(skewness) && std::abs(skewness) >= min_skewness) {
      frame.oriented_by_skewness = true;
      if (skewness < 0.0) frame.min_axis = -frame.min_axis;
    }
  }
  frame.max_axis = cv::Point2d(-frame.min_axis.y, frame.min_axis.x);
  return frame;
}

}  // namespace agarre::grasp
