// The closed quadratic B-spline: evaluation, derivatives, normals, sampling, nearest
// parameter, length and rigid motion.
#include "agarre/tracking/bspline.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "agarre/vision/contour.hpp"
#include "shapes.hpp"

namespace agarre::tracking {

namespace {
double distance(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }
}  // namespace

TEST_CASE("a span starts at the midpoint of its first two control points", "[bspline]") {
  const ClosedBSpline spline({{0, 0}, {100, 0}, {100, 100}, {0, 100}});
  // Span j is influenced by P_{j-1}, P_j, P_{j+1}: it starts at (P_{j-1} + P_j) / 2.
  CHECK(distance(spline.point(0.0), {0, 50}) < 1e-12);
  CHECK(distance(spline.point(1.0), {50, 0}) < 1e-12);
  CHECK(distance(spline.point(0.5), {12.5, 12.5}) < 1e-12);
  // Wrapping: t and t + n name the same point, negative t too.
  CHECK(distance(spline.point(-0.25), spline.point(3.75)) < 1e-12);
  CHECK(distance(spline.point(5.3), spline.point(1.3)) < 1e-12);
  CHECK(distance(spline.point_at(0.25), spline.point(1.0)) < 1e-12);
}

TEST_CASE("derivative and normal agree with finite differences and point inward", "[bspline]") {
  const ClosedBSpline spline = test::lobed_spline({200, 200}, 100, 3, 0.3, 12);
  REQUIRE(vision::signed_area(std::vector<cv::Point2d>(spline.control_points())) > 0.0);  // clockwise
  const double h = 1e-6;
  for (double t = 0.05; t < 12.0; t += 0.37) {
    const cv::Point2d numeric = (spline.point(t + h) - spline.point(t - h)) / (2 * h);
    CHECK(distance(numeric, spline.derivative(t)) < 1e-4);
    const cv::Point2d normal = spline.unit_normal(t);
    CHECK(std::abs(normal.dot(spline.unit_tangent(t))) < 1e-12);
    CHECK(std::hypot(normal.x, normal.y) == Approx(1.0));
  }
  // C1 at the knots: the derivative is continuous where spans meet.
  for (int j = 0; j < 12; ++j) CHECK(distance(spline.derivative(j - 1e-9), spline.derivative(j + 1e-9)) < 1e-5);
  // On a convex clockwise curve the normal points to the centre.
  const ClosedBSpline disk = test::lobed_spline({0, 0}, 100, 1, 0.0, 10);
  for (double s = 0.0; s < 1.0; s += 0.1)
    CHECK(disk.normal_at(s).dot(-disk.point_at(s)) > 0.99 * std::hypot(disk.point_at(s).x, disk.point_at(s).y));
}

TEST_CASE("nearest parameter recovers the parameter of a point near the spline", "[bspline]") {
  const ClosedBSpline spline = test::lobed_spline({200, 200}, 100, 3, 0.3, 12);
  for (double t = 0.0; t < 12.0; t += 0.23) {
    const cv::Point2d off = spline.point(t) + 2.0 * spline.unit_normal(t);
    const double found = spline.nearest_parameter(off);
    const double difference = std::remainder(found - t, 12.0);
    INFO("t = " << t << ", found " << found);
    CHECK(std::abs(difference) < 1e-6);
  }
}

TEST_CASE("length of a spline on a regular polygon approaches the circle's", "[bspline]") {
  // With many control points on a circle of radius R the curve lies between R cos(pi/n) and R.
  const ClosedBSpline spline = test::lobed_spline({0, 0}, 100, 1, 0.0, 64);
  CHECK(spline.length() == Approx(2 * std::numbers::pi * 100 * std::cos(std::numbers::pi / 64)).epsilon(2e-3));
  std::vector<cv::Point2d> samples;
  spline.sample(20000, samples);
  CHECK(spline.length() == Approx(vision::closed_length(samples)).epsilon(1e-6));
}

TEST_CASE("a similarity moves the samples at every s like the control points", "[bspline]") {
  const ClosedBSpline spline = test::lobed_spline({200, 200}, 100, 3, 0.3, 12);
  const Similarity motion = Similarity::about({200, 200}, 1.3, 0.7, {15, -8});
  ClosedBSpline moved = spline;
  moved.transform(motion.linear(), motion.translation);
  for (double s = 0.0; s < 1.0; s += 0.01) CHECK(distance(moved.point_at(s), motion.apply(spline.point_at(s))) < 1e-9);
  CHECK(moved.length() == Approx(1.3 * spline.length()));
}

}  // namespace agarre::tracking
