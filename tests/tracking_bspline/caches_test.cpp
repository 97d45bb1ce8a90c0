// The translators' caches: the grid of the contour translated onto last (contour_index_cache.hpp)
// is reused only for the same points and answers as a fresh one; a refused set-up is remembered
// per contour (spline_cache.hpp), the oldest forgotten beyond the capacity.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "agarre/tracking/contour_index_cache.hpp"
#include "agarre/tracking/spline_cache.hpp"

namespace agarre::tracking {
namespace {

std::vector<cv::Point2d> circle(cv::Point2d centre, double radius, int count) {
  std::vector<cv::Point2d> points;
  for (int i = 0; i < count; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / count;
    points.push_back(centre + radius * cv::Point2d(std::cos(angle), std::sin(angle)));
  }
  return points;
}

}  // namespace

TEST_CASE("the contour index cache reuses the grid only for the same points", "[caches]") {
  ContourIndexCache cache;
  const std::vector<cv::Point2d> first = circle({100, 100}, 50, 200);
  const PolylineIndex* kept = &cache.index_of(first);
  {
    const std::vector<cv::Point2d> same = first;  // equal points in another vector
    CHECK(&cache.index_of(same) == kept);
  }
  // The grid holds its own copy: it still answers once the caller's vector is gone.
  const PolylineIndex fresh(first);
  for (const cv::Point2d p : {cv::Point2d(100, 100), cv::Point2d(160, 100), cv::Point2d(0, 0)})
    CHECK(cache.index_of(first).nearest(p).distance == Approx(fresh.nearest(p).distance));

  std::vector<cv::Point2d> moved = first;
  moved[17].x += 3.0;
  const PolylineIndex& rebuilt = cache.index_of(moved);
  const PolylineIndex reference(moved);
  CHECK(rebuilt.nearest(moved[17]).distance == Approx(0.0).margin(1e-12));
  CHECK(rebuilt.nearest({153, 100}).distance == Approx(reference.nearest({153, 100}).distance));
}

TEST_CASE("a refused set-up is remembered per contour, the oldest forgotten beyond the capacity", "[caches]") {
  SplineCache cache(2);
  const std::vector<cv::Point2d> a = circle({0, 0}, 10, 40), b = circle({50, 0}, 10, 40), c = circle({0, 50}, 10, 40);
  CHECK_FALSE(cache.refusal(a));
  cache.insert_refusal(a, "a: too short");
  REQUIRE(cache.refusal(a));
  CHECK(*cache.refusal(a) == "a: too short");
  CHECK_FALSE(cache.refusal(b));
  cache.insert_refusal(b, "b");
  cache.insert_refusal(c, "c");
  CHECK_FALSE(cache.refusal(a));
  CHECK(cache.refusal(b));
  CHECK(cache.refusal(c));
  // Refusals do not stand in for splines.
  CHECK_FALSE(cache.find(b));
  CHECK_FALSE(cache.newest());
}

}  // namespace agarre::tracking
