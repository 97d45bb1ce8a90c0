// The polyline index (polyline_index.hpp) answers as the all-pairs search it replaces: the same
// nearest distance and the same crossing of a line, on random closed polylines (smooth, jagged,
// with long and zero-length segments) and on an MPEG-7 contour, for queries near and far.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "agarre/tracking/polyline_index.hpp"
#include "shapes.hpp"

namespace agarre::tracking {
namespace {

double cross(cv::Point2d a, cv::Point2d b) { return a.x * b.y - a.y * b.x; }

// The references: every segment tried.
double brute_nearest(const std::vector<cv::Point2d>& points, cv::Point2d p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const cv::Point2d a = points[i], ab = points[(i + 1) % points.size()] - a;
    const double length2 = ab.dot(ab);
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, cv::norm(p - (a + t * ab)));
  }
  return best;
}

std::optional<double> brute_crossing(const std::vector<cv::Point2d>& points, cv::Point2d origin, cv::Point2d d,
                                     double range) {
  std::optional<double> best;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const cv::Point2d a = points[i], ab = points[(i + 1) % points.size()] - a;
    const double denominator = cross(d, ab);
    if (std::abs(denominator) <= 1e-12 * cv::norm(ab) * cv::norm(d)) continue;
    const double lambda = cross(a - origin, ab) / denominator;
    const double along = cross(a - origin, d) / denominator;
    if (along < 0.0 || along > 1.0 || std::abs(lambda) > range) continue;
    if (!best || std::abs(lambda) < std::abs(*best)) best = lambda;
  }
  return best;
}

// A star-like closed polyline: `n` points at radius r(theta) with noise, some repeated.
std::vector<cv::Point2d> random_polyline(std::mt19937& rng, int n, double jag) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<cv::Point2d> points;
  for (int i = 0; i < n; ++i) {
    const double theta = 2.0 * CV_PI * i / n;
    const double r = 100.0 * (1.0 + 0.4 * std::cos(5 * theta)) * (1.0 + jag * (unit(rng) - 0.5));
    points.emplace_back(300.0 + r * std::cos(theta), 250.0 + r * std::sin(theta));
    if (unit(rng) < 0.05) points.push_back(points.back());  // a zero-length segment
  }
  return points;
}

void check_against_brute_force(const std::vector<cv::Point2d>& points, std::mt19937& rng) {
  const PolylineIndex index(points);
  std::uniform_real_distribution<double> coordinate(-200.0, 800.0), angle(0.0, 2.0 * CV_PI);
  for (int q = 0; q < 300; ++q) {
    const cv::Point2d p(coordinate(rng), coordinate(rng));
    const PolylineIndex::Nearest nearest = index.nearest(p);
    REQUIRE(nearest.segment >= 0);
    CHECK(nearest.distance == Approx(brute_nearest(points, p)).margin(1e-9));
    CHECK(cv::norm(nearest.point - p) == Approx(nearest.distance).margin(1e-9));
    const double a = angle(rng);
    const cv::Point2d direction(2.0 * std::cos(a), 2.0 * std::sin(a));  // not unit: lambda scales
    for (const double range : {5.0, 60.0, 1e4}) {
      const auto expected = brute_crossing(points, p, direction, range);
      const auto crossing = index.nearest_crossing(p, direction, range);
      REQUIRE(crossing.has_value() == expected.has_value());
      if (expected) CHECK(std::abs(crossing->lambda) == Approx(std::abs(*expected)).margin(1e-9));
    }
  }
}

}  // namespace

TEST_CASE("the polyline index answers as the all-pairs search", "[polyline_index]") {
  std::mt19937 rng(7);
  SECTION("smooth") { check_against_brute_force(random_polyline(rng, 800, 0.0), rng); }
  SECTION("jagged, with repeated points") { check_against_brute_force(random_polyline(rng, 1500, 0.3), rng); }
  SECTION("a few long segments") { check_against_brute_force(random_polyline(rng, 7, 0.2), rng); }
  SECTION("an MPEG-7 outline") { check_against_brute_force(test::mpeg7("octopus-1").external().points, rng); }
}

TEST_CASE("the polyline index of degenerate polylines", "[polyline_index]") {
  const std::vector<cv::Point2d> empty;
  CHECK(PolylineIndex(empty).nearest({1, 2}).segment == -1);
  CHECK_FALSE(PolylineIndex(empty).nearest_crossing({1, 2}, {1, 0}, 10.0));
  const std::vector<cv::Point2d> one_point{{5, 5}, {5, 5}};
  const PolylineIndex single(one_point);
  CHECK(single.nearest({8, 9}).distance == Approx(5.0));
  const std::vector<cv::Point2d> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const PolylineIndex index(square);
  CHECK_FALSE(index.nearest_crossing({5, 5}, {0, 0}, 100.0));  // no direction
  const auto crossing = index.nearest_crossing({5, 5}, {1, 0}, 100.0);
  REQUIRE(crossing);
  CHECK(std::abs(crossing->lambda) == Approx(5.0));
  CHECK_FALSE(index.nearest_crossing({5, 5}, {1, 0}, 4.0));  // out of range
  CHECK(index.nearest_crossing({-50, 5}, {1, 0}, 100.0)->lambda == Approx(50.0));  // from outside the grid
}

}  // namespace agarre::tracking
