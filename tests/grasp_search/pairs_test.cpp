// The compatible pairs of regions (§5.2.4, compatible_regions.hpp) found through the angle-sorted
// window are exactly those of the loop over every pair, on every 7th MPEG-7 dev image (100
// silhouettes, from a few regions to a few hundred) and on facing-point queries alike.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <tuple>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include "agarre/grasp/compatible_regions.hpp"
#include "agarre/grasp/facing_point.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

// The definition, pair by pair (the loop the window replaced).
std::vector<std::tuple<int, int, GraspType>> every_pair(const vision::ObjectDescription& object,
                                                        const std::vector<GraspRegion>& regions, double beta_deg) {
  const double max_dot = -std::cos(2.0 * beta_deg * std::numbers::pi / 180.0);
  const double tan_beta = std::tan(beta_deg * std::numbers::pi / 180.0);
  const auto sweeps = [&](const GraspRegion& from, const GraspRegion& to) {
    const cv::Point2d across(-from.inward_normal.y, from.inward_normal.x);
    Extent swept = region_extent(from, object.contours[from.contour].points, across);
    const cv::Point2d between =
        object.contours[to.contour].points[to.centre] - object.contours[from.contour].points[from.centre];
    const double widening = std::abs(between.dot(from.inward_normal)) * tan_beta;
    swept.low -= widening, swept.high += widening;
    return swept.overlaps(region_extent(to, object.contours[to.contour].points, across));
  };
  std::vector<std::tuple<int, int, GraspType>> out;
  for (std::size_t a = 0; a < regions.size(); ++a)
    for (std::size_t b = a + 1; b < regions.size(); ++b) {
      const GraspRegion &ra = regions[a], &rb = regions[b];
      if (ra.inward_normal.dot(rb.inward_normal) > max_dot) continue;
      const cv::Point2d a_to_b = object.contours[rb.contour].points[rb.centre] - object.contours[ra.contour].points[ra.centre];
      const double towards_b = ra.inward_normal.dot(a_to_b), towards_a = -rb.inward_normal.dot(a_to_b);
      const bool squeezing = towards_b > 0.0 && towards_a > 0.0, expansion = towards_b < 0.0 && towards_a < 0.0;
      if ((!squeezing && !expansion) || !sweeps(ra, rb) || !sweeps(rb, ra)) continue;
      out.emplace_back(static_cast<int>(a), static_cast<int>(b), squeezing ? GraspType::squeezing : GraspType::expansion);
    }
  return out;
}

// The facing point by its definition: every contour point tried.
std::optional<int> facing_point_by_every_point(const vision::ObjectDescription& object, const GraspRegion& region) {
  if (region.contour != 0) return std::nullopt;
  const auto& points = object.external().points;
  const int n = static_cast<int>(points.size());
  const cv::Point2d normal = region.inward_normal, across(-normal.y, normal.x);
  double farthest = points[0].dot(normal);
  for (const cv::Point2d& p : points) farthest = std::max(farthest, p.dot(normal));
  int best = -1;
  double best_offset = 0.0;
  for (int i = 0; i < n; ++i) {
    if (points[i].dot(normal) < farthest - 0.5) continue;
    const double offset = std::abs(points[i].dot(across) - object.moments.centroid.dot(across));
    if (best < 0 || offset < best_offset) best = i, best_offset = offset;
  }
  if ((best - region.first + n) % n < region.count) return std::nullopt;
  const Extent extent = region_extent(region, points, across);
  const double at = points[best].dot(across);
  if (at < extent.low || at > extent.high) return std::nullopt;
  return best;
}

}  // namespace

TEST_CASE("compatible pairs and facing points equal their definitions on MPEG-7 silhouettes", "[pairs][mpeg7]") {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(AGARRE_MPEG7_DIR))
    if (entry.path().extension() == ".png") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  REQUIRE(paths.size() >= 100);
  const SearchParams params = test::params_for(400.0);
  GraspSearcher searcher(params);
  vision::ObjectExtractor extractor;
  vision::ObjectList objects;
  int images = 0, pairs = 0, facing = 0;
  for (std::size_t i = 0; i < paths.size(); i += 7) {
    cv::Mat binary = cv::imread(paths[i].string(), cv::IMREAD_GRAYSCALE);
    REQUIRE(!binary.empty());
    REQUIRE(extractor.extract(binary > 0, objects).ok);
    const vision::ObjectDescription& object = *std::max_element(
        objects.objects.begin(), objects.objects.end(),
        [](const auto& a, const auto& b) { return a.moments.area_px2 < b.moments.area_px2; });
    SearchResult result;
    searcher.search(object, result);
    if (result.regions.empty()) continue;
    ++images;
    INFO(paths[i].filename().string() << ": " << result.regions.size() << " regions");
    const auto expected = every_pair(object, result.regions, params.evaluation.thresholds.beta_deg);
    REQUIRE(result.pairs.size() == expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      CHECK(result.pairs[k].first == std::get<0>(expected[k]));
      CHECK(result.pairs[k].second == std::get<1>(expected[k]));
      CHECK(result.pairs[k].type == std::get<2>(expected[k]));
    }
    pairs += static_cast<int>(expected.size());
    const ContourSupport support(object.external().points);
    for (const GraspRegion& region : result.regions) {
      const auto found = facing_point(object, region, support);
      CHECK(found == facing_point_by_every_point(object, region));
      facing += found.has_value();
    }
  }
  CHECK(images >= 90);
  CHECK(pairs > 1000);  // the comparison saw pairs, and facing points
  CHECK(facing > 100);
}
