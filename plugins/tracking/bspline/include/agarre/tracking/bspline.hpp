// A closed, uniform, quadratic approximating B-spline in image space (thesis §4.4): the
// contour representation of the B-spline set-up, the RRP coordinates and the tracker.
#pragma once

#include <vector>

#include <opencv2/core/types.hpp>

namespace agarre::tracking {

// Quadratic because the thesis's construction is quadratic: every span is influenced by three
// consecutive control points (§4.4.2, the two failure cases), and a control polygon whose
// edges are the contour tangents at the knots (control points = intersections of tangents)
// is exactly the polygon of a quadratic spline, which touches each edge at its midpoint.
//
// Parameter t in [0, n) for n control points; span j is t in [j, j + 1), influenced by
// P_{j-1}, P_j, P_{j+1} (indices modulo n), and runs from the midpoint of P_{j-1} P_j to the
// midpoint of P_j P_{j+1}. The normalised parameter is s = t / n in [0, 1).
class ClosedBSpline {
 public:
  ClosedBSpline() = default;
  // Precondition: at least min_control_points() points.
  explicit ClosedBSpline(std::vector<cv::Point2d> control_points);

  static constexpr int min_control_points() { return 3; }

  const std::vector<cv::Point2d>& control_points() const { return control_points_; }
  int control_point_count() const { return static_cast<int>(control_points_.size()); }
  int span_count() const { return control_point_count(); }
  bool empty() const { return control_points_.empty(); }

  // Point, first derivative (dC/dt) and unit normal at parameter t (any real, wrapped).
  cv::Point2d point(double t) const;
  cv::Point2d derivative(double t) const;
  cv::Point2d unit_tangent(double t) const;
  // The tangent turned +90 degrees on the screen (v down): for a clockwise spline it points
  // to the right of the way, into the region it encloses. Zero where the derivative is zero.
  cv::Point2d unit_normal(double t) const;

  // Normalised parameter s in [0, 1).
  cv::Point2d point_at(double s) const { return point(s * span_count()); }
  cv::Point2d normal_at(double s) const { return unit_normal(s * span_count()); }

  // `count` points at s = i / count, i = 0 .. count - 1 (out is resized).
  void sample(int count, std::vector<cv::Point2d>& out) const;
  // The parameter t of the point of the spline nearest to `point` (coarse scan, then Newton).
  double nearest_parameter(cv::Point2d point) const;
  // Arc length of the closed curve (Gauss-Legendre quadrature, 5 nodes per span).
  double length() const;

  // Apply x -> A x + b to every control point: the spline moves rigidly (B-splines are
  // affine invariant), and its samples at a given s move with it.
  void transform(const cv::Matx22d& linear, cv::Point2d offset);

 private:
  int wrap(int index) const;
  std::vector<cv::Point2d> control_points_;
};

}  // namespace agarre::tracking
