// Grasp regions (thesis §5.2.7 step 1, figures 5.3 and 5.4): flat runs of points, the turn limit
// that cuts a disk into small regions, the minimum size, holes.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/grasp/grasp_regions.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

std::vector<GraspRegion> regions_of(const vision::ObjectDescription& object, const RegionParams& params, int k = 5) {
  std::vector<GraspRegion> regions;
  std::vector<PointGeometry> geometry;
  for (int c = 0; c < static_cast<int>(object.contours.size()); ++c) {
    contour_geometry(object.contours[c], k, CurvatureMeasure::k_torsion, geometry);
    extract_regions(c, geometry, params, regions);
  }
  return regions;
}

}  // namespace

TEST_CASE("a rectangle has one region per side, with the side's inward normal", "[regions]") {
  const auto object = test::rectangle({100, 100, 200, 80});
  const auto regions = regions_of(object, {});
  REQUIRE(regions.size() == 4);
  const std::vector<cv::Point2d> normals{{0, 1}, {-1, 0}, {0, -1}, {1, 0}};  // top, right, bottom, left
  for (const cv::Point2d& expected : normals) {
    const auto match = std::find_if(regions.begin(), regions.end(),
                                    [&](const GraspRegion& r) { return r.inward_normal.dot(expected) > 0.999; });
    REQUIRE(match != regions.end());
    const int side = expected.y != 0 ? 200 : 80;
    CHECK(match->count >= side - 2 * 8);  // all but the corners' neighbourhoods
    CHECK(match->count <= side);
    CHECK(match->turn_deg <= RegionParams{}.max_turn_deg);  // the normals turn near the corners
  }
}

TEST_CASE("a disk is cut into small regions by the turn limit (figure 5.4)", "[regions]") {
  const auto object = test::disk({200, 200}, 60);
  RegionParams params;
  const auto regions = regions_of(object, params);
  INFO("regions: " << regions.size());
  CHECK(regions.size() >= 360 / 20 - 1);
  CHECK(regions.size() <= 360 / 20 + 2);
  for (const GraspRegion& r : regions) {
    CHECK(r.turn_deg <= params.max_turn_deg);
    // A 20 deg arc of a 60 px radius is about 21 px.
    CHECK(r.count <= 30);
  }
  // Without the limit the disk would be one or two regions covering half of it each.
  params.max_turn_deg = 180.0;
  const auto halves = regions_of(object, params);
  REQUIRE(!halves.empty());
  CHECK(halves.size() <= 3);
  CHECK(halves.front().count >= object.external().point_count() / 3);
}

TEST_CASE("flat means an angle of at least alpha", "[regions]") {
  const auto object = test::disk({200, 200}, 30);  // k = 5: angle about 168 deg everywhere
  RegionParams params;
  params.alpha_deg = 160.0;
  CHECK(!regions_of(object, params).empty());
  params.alpha_deg = 175.0;
  CHECK(regions_of(object, params).empty());
}

TEST_CASE("runs shorter than the minimum size are dropped", "[regions]") {
  const auto object = test::rectangle({100, 100, 200, 30});
  RegionParams params;
  params.min_points = 25;  // the short sides keep about 14 flat points
  const auto regions = regions_of(object, params);
  CHECK(regions.size() == 2);
  for (const GraspRegion& r : regions) CHECK(std::abs(r.inward_normal.y) > 0.999);
}

TEST_CASE("holes have regions of their own", "[regions]") {
  cv::Mat image = test::blank();
  cv::rectangle(image, cv::Rect(50, 50, 300, 300), 255, cv::FILLED);
  cv::rectangle(image, cv::Rect(150, 150, 100, 60), 0, cv::FILLED);
  const auto object = test::describe(image);
  REQUIRE(object.contours.size() == 2);
  const auto regions = regions_of(object, {});
  const auto on_hole = std::count_if(regions.begin(), regions.end(), [](const GraspRegion& r) { return r.contour == 1; });
  CHECK(on_hole == 4);
  for (const GraspRegion& r : regions) {
    if (r.contour != 1) continue;
    // The hole's top side: the material is above it, so its inward normal points up (-v).
    const cv::Point2d p = object.contours[1].points[r.centre];
    if (std::abs(p.y - 150) < 2) CHECK(r.inward_normal.y < -0.999);
  }
}
