// Corner contacts (docs/grasp-search.md "Corner contacts", SearchParams::facing_point_contacts)
// and a gripper whose opening changes between searches (GraspSearcher::set_gripper).
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "agarre/grasp/facing_point.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

// An equilateral triangle of side `side` px, centred in a 400 x 400 image, one side at the bottom.
vision::ObjectDescription triangle(double side) {
  const double h = side * std::sqrt(3.0) / 2.0;
  return test::polygon({cv::Point(static_cast<int>(200 - side / 2), static_cast<int>(200 + h / 3)),
                        cv::Point(static_cast<int>(200 + side / 2), static_cast<int>(200 + h / 3)),
                        cv::Point(200, static_cast<int>(200 - 2 * h / 3))});
}

double distance(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

TEST_CASE("a triangle has no two opposed sides: no grasp under the thesis's pairs of regions", "[search][corner]") {
  const auto object = triangle(150.0);
  GraspSearcher searcher(test::params_for(300.0));
  SearchResult result;
  CHECK(searcher.search(object, result) == SearchStatus::no_compatible_pair);
  CHECK(result.regions.size() >= 3);
}

TEST_CASE("with corner contacts a triangle is squeezed from a side to the opposite corner", "[search][corner]") {
  const double side = 150.0;
  const auto object = triangle(side);
  SearchParams params = test::params_for(300.0);
  params.facing_point_contacts = true;
  GraspSearcher searcher(params);
  SearchResult result;
  REQUIRE(searcher.search(object, result) == SearchStatus::ok);
  REQUIRE(result.best);
  const GraspCandidate& top = result.candidates.front();
  CHECK(top.region1 >= 0);
  CHECK(top.region2 == -1);
  CHECK(top.evaluation.type == GraspType::squeezing);
  CHECK(top.evaluation.feasible);
  // The altitude: as long as the triangle's height, through the centroid, one end at a corner.
  CHECK(top.evaluation.opening_px == Approx(side * std::sqrt(3.0) / 2.0).margin(4.0));
  CHECK(top.evaluation.gamma_px < 3.0);
  const std::vector<cv::Point2d> corners{{200 - side / 2, 200 + side * std::sqrt(3.0) / 6},
                                         {200 + side / 2, 200 + side * std::sqrt(3.0) / 6},
                                         {200, 200 - side * std::sqrt(3.0) / 3}};
  double nearest_corner = 1e9;
  for (const cv::Point2d& c : corners) nearest_corner = std::min(nearest_corner, distance(c, top.point2));
  CHECK(nearest_corner < 4.0);
  // The corner is not flat: the one test it fails is its contour angle (α2), within a tolerance of 1.
  CHECK(top.evaluation.alpha2_deg < params.evaluation.thresholds.alpha_deg);
  CHECK(top.evaluation.failing == 1);
}

TEST_CASE("corner contacts are a fallback: a rectangle keeps its pair of opposed sides", "[search][corner]") {
  const auto object = test::rectangle({100, 100, 200, 80});
  SearchParams params = test::params_for(150.0);
  GraspSearcher plain(params);
  params.facing_point_contacts = true;
  GraspSearcher with_corners(params);
  SearchResult a, b;
  REQUIRE(plain.search(object, a) == SearchStatus::ok);
  REQUIRE(with_corners.search(object, b) == SearchStatus::ok);
  CHECK(a.candidates.size() == b.candidates.size());
  CHECK(b.best->location1() == a.best->location1());
  CHECK(b.best->location2() == a.best->location2());
}

TEST_CASE("the facing point: the farthest point along a region's normal, when its line meets the region", "[corner]") {
  const auto object = triangle(150.0);
  GraspSearcher searcher(test::params_for(300.0));
  SearchResult result;
  searcher.search(object, result);
  const auto& points = object.external().points;
  int facing = 0;
  for (const GraspRegion& region : result.regions) {
    const auto point = facing_point(object, region);
    if (!point) continue;
    ++facing;
    for (const cv::Point2d& p : points) CHECK(p.dot(region.inward_normal) <= points[*point].dot(region.inward_normal) + 1e-9);
  }
  CHECK(facing >= 3);  // each side faces its opposite corner

  SECTION("a region on a hole has none") {
    const auto ring = test::ring({200, 200}, 100, 60);
    GraspSearcher ring_searcher(test::params_for(300.0));
    SearchResult ring_result;
    ring_searcher.search(ring, ring_result);
    for (const GraspRegion& region : ring_result.regions)
      if (region.contour != 0) CHECK_FALSE(facing_point(ring, region));
  }
  SECTION("an L's short arm does not face the corner beside it") {
    // The outer side of the L's foot faces the top of the upright, off the foot's extent.
    const auto l_shape = test::polygon({{100, 100}, {140, 100}, {140, 260}, {300, 260}, {300, 300}, {100, 300}});
    GraspSearcher l_searcher(test::params_for(400.0));
    SearchResult l_result;
    l_searcher.search(l_shape, l_result);
    for (const GraspRegion& region : l_result.regions) {
      const auto point = facing_point(l_shape, region);
      if (!point) continue;
      const cv::Point2d across(-region.inward_normal.y, region.inward_normal.x);
      const Extent extent = region_extent(region, l_shape.external().points, across);
      const double at = l_shape.external().points[*point].dot(across);
      CHECK(at >= extent.low);
      CHECK(at <= extent.high);
    }
  }
}

TEST_CASE("set_gripper: a smaller opening sends the search across a long rectangle", "[search][gripper]") {
  const auto object = test::rectangle({50, 150, 300, 60});
  GraspSearcher searcher(test::params_for(1000.0));
  SearchResult result;
  REQUIRE(searcher.search(object, result) == SearchStatus::ok);
  GripperModel gripper = searcher.params().evaluation.gripper;
  gripper.max_opening_px = 100.0;  // the object came closer, or the gripper is smaller
  searcher.set_gripper(gripper);
  CHECK(searcher.params().evaluation.gripper.max_opening_px == 100.0);
  REQUIRE(searcher.search(object, result) == SearchStatus::ok);
  CHECK(result.candidates.front().evaluation.opening_px < 100.0);
  CHECK(std::abs(result.best->point1().y - result.best->point2().y) > 50.0);  // across: top to bottom

  gripper.max_opening_px = 30.0;  // narrower than the rectangle
  searcher.set_gripper(gripper);
  CHECK(searcher.search(object, result) == SearchStatus::none_feasible);

  GripperModel broken = gripper;
  broken.max_opening_px = -1.0;
  CHECK_THROWS_WITH(searcher.set_gripper(broken), Catch::Contains("max_opening_px"));
  CHECK(searcher.params().evaluation.gripper.max_opening_px == 30.0);  // unchanged
}
