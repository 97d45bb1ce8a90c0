#include "agarre/tracking/bspline.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

namespace agarre::tracking {

namespace {

struct SpanPosition {
  int span = 0;
  double u = 0.0;  // local parameter in [0, 1)
};

SpanPosition locate(double t, int spans) {
  double wrapped = std::fmod(t, static_cast<double>(spans));
  if (wrapped < 0.0) wrapped += spans;
  int span = static_cast<int>(std::floor(wrapped));
  if (span >= spans) span = spans - 1;  // fmod rounding at the top end
  return {span, wrapped - span};
}

double squared_norm(cv::Point2d v) { return v.dot(v); }

}  // namespace

ClosedBSpline::ClosedBSpline(std::vector<cv::Point2d> control_points) : control_points_(std::move(control_points)) {
  assert(control_point_count() >= min_control_points());
}

int ClosedBSpline::wrap(int index) const {
  const int n = control_point_count();
  return ((index % n) + n) % n;
}

cv::Point2d ClosedBSpline::point(double t) const {
  const auto [j, u] = locate(t, span_count());
  const double b0 = 0.5 * (1.0 - u) * (1.0 - u);
  const double b1 = 0.5 + u - u * u;
  const double b2 = 0.5 * u * u;
  return b0 * control_points_[wrap(j - 1)] + b1 * control_points_[j] + b2 * control_points_[wrap(j + 1)];
}

cv::Point2d ClosedBSpline::derivative(double t) const {
  const auto [j, u] = locate(t, span_count());
  return (1.0 - u) * (control_points_[j] - control_points_[wrap(j - 1)]) +
         u * (control_points_[wrap(j + 1)] - control_points_[j]);
}

cv::Point2d ClosedBSpline::unit_tangent(double t) const {
  const cv::Point2d d = derivative(t);
  const double norm = std::sqrt(squared_norm(d));
  return norm > 0.0 ? d / norm : cv::Point2d();
}

cv::Point2d ClosedBSpline::unit_normal(double t) const {
  const cv::Point2d tangent = unit_tangent(t);
  return {-tangent.y, tangent.x};
}

void ClosedBSpline::sample(int count, std::vector<cv::Point2d>& out) const {
  out.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out[i] = point_at(static_cast<double>(i) / count);
}

double ClosedBSpline::nearest_parameter(cv::Point2d target) const {
  constexpr int coarse_per_span = 16;
  const int coarse = coarse_per_span * span_count();
  double best_t = 0.0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < coarse; ++i) {
    const double t = static_cast<double>(i) / coarse_per_span;
    const double d2 = squared_norm(point(t) - target);
    if (d2 < best_d2) best_d2 = d2, best_t = t;
  }
  // Newton on f(t) = (C(t) - target) . C'(t); C'' is constant on a span of a quadratic.
  const double step = 1.0 / coarse_per_span;
  double t = best_t;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const auto [j, u] = locate(t, span_count());
    const cv::Point2d second =
        control_points_[wrap(j + 1)] - 2.0 * control_points_[j] + control_points_[wrap(j - 1)];
    const cv::Point2d offset = point(t) - target;
    const cv::Point2d first = derivative(t);
    const double f = offset.dot(first);
    const double df = first.dot(first) + offset.dot(second);
    if (df <= 0.0) break;
    const double next = std::clamp(t - f / df, best_t - step, best_t + step);
    if (std::abs(next - t) < 1e-12) break;
    t = next;
  }
  if (squared_norm(point(t) - target) > best_d2) t = best_t;
  const double n = span_count();
  t = std::fmod(t, n);
  return t < 0.0 ? t + n : t;
}

double ClosedBSpline::length() const {
  static constexpr std::array<double, 5> nodes = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                                  0.5384693101056831, 0.9061798459386640};
  static constexpr std::array<double, 5> weights = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                                    0.4786286704993665, 0.2369268850561891};
  double total = 0.0;
  for (int j = 0; j < span_count(); ++j)
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const cv::Point2d d = derivative(j + 0.5 * (nodes[i] + 1.0));
      total += 0.5 * weights[i] * std::sqrt(squared_norm(d));
    }
  return total;
}

void ClosedBSpline::transform(const cv::Matx22d& linear, cv::Point2d offset) {
  for (cv::Point2d& p : control_points_) p = cv::Point2d(linear * cv::Vec2d(p.x, p.y)) + offset;
}

}  // namespace agarre::tracking
