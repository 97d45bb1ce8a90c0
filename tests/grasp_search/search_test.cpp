// The grasp search (thesis §5.2.7, algorithm 5.1) on shapes whose right answer is known
// (issue 4, "Done when"); every selected grasp is checked for Nguyen's force closure with
// mu = tan(beta), independently of the library's normals.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/grasp/grasp_search.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

SearchResult search(const vision::ObjectDescription& object, const SearchParams& params) {
  GraspSearcher searcher(params);
  SearchResult result;
  searcher.search(object, result);
  return result;
}

// What every successful search must give: a best grasp equal to the first candidate, sorted
// candidates, and force closure for the friction cone of half-angle beta.
void check_selected(const vision::ObjectDescription& object, const SearchResult& result, const SearchParams& params) {
  REQUIRE(result.status == SearchStatus::ok);
  REQUIRE(result.reason.empty());
  REQUIRE(result.best);
  REQUIRE(!result.candidates.empty());
  const GraspCandidate& top = result.candidates.front();
  CHECK(result.best->location1() == top.first);
  CHECK(result.best->location2() == top.second);
  CHECK(result.best->type() == top.evaluation.type);
  for (std::size_t i = 1; i < result.candidates.size(); ++i)
    CHECK(!better(result.candidates[i].evaluation, result.candidates[i - 1].evaluation));
  CHECK(top.evaluation.feasible);
  const double mu = std::tan(params.evaluation.thresholds.beta_deg * std::numbers::pi / 180.0);
  CHECK(test::force_closure(object, top.first, top.second, mu, effective_k(params.evaluation)));
}

}  // namespace

TEST_CASE("a rectangle longer than the opening is squeezed across its long sides, through the centroid", "[search]") {
  const auto object = test::rectangle({100, 100, 200, 80});
  for (const auto measure : {CurvatureMeasure::k_torsion, CurvatureMeasure::k_cosine}) {
    SearchParams params = test::params_for(150.0);
    params.evaluation.measure = measure;
    const auto result = search(object, params);
    check_selected(object, result, params);
    const GraspEvaluation& best = result.candidates.front().evaluation;
    CHECK(best.type == GraspType::squeezing);
    CHECK(best.opening_px == Approx(79.0).margin(1.0));
    CHECK(best.gamma_px < 2.0);
    CHECK(best.failing == 0);
    CHECK(std::abs(result.best->point1().y - result.best->point2().y) > 75.0);  // top to bottom
    // Across the short sides (199 px) the gripper does not open enough.
    const bool has_long_grasp = std::any_of(result.candidates.begin(), result.candidates.end(), [](const auto& c) {
      return c.evaluation.opening_px > 190.0 && !c.evaluation.feasible;
    });
    CHECK(has_long_grasp);
  }
}

TEST_CASE("a disk is squeezed across a diameter", "[search]") {
  const auto object = test::disk({200, 200}, 60);
  const SearchParams params = test::params_for(150.0);
  const auto result = search(object, params);
  check_selected(object, result, params);
  CHECK(result.regions.size() >= 15);
  const GraspEvaluation& best = result.candidates.front().evaluation;
  CHECK(best.type == GraspType::squeezing);
  CHECK(best.opening_px == Approx(120.0).margin(2.0));
  CHECK(best.gamma_px < 3.0);
  CHECK(best.failing == 0);
}

TEST_CASE("a ring is squeezed across its outer contour and expanded inside its hole", "[search]") {
  const auto object = test::ring({200, 200}, 90, 40);
  REQUIRE(object.contours.size() == 2);
  const SearchParams params = test::params_for(250.0);
  const auto result = search(object, params);
  check_selected(object, result, params);
  const auto has = [&](int contour, GraspType type) {
    return std::any_of(result.candidates.begin(), result.candidates.end(), [&](const GraspCandidate& c) {
      return c.first.contour == contour && c.second.contour == contour && c.evaluation.type == type &&
             c.evaluation.failing == 0;
    });
  };
  CHECK(has(0, GraspType::squeezing));
  CHECK(has(1, GraspType::expansion));
  // Across the wall (outer contour against the hole, 50 px): squeezing, on a radial line.
  const bool across_wall = std::any_of(result.candidates.begin(), result.candidates.end(), [](const auto& c) {
    return c.first.contour != c.second.contour && c.evaluation.type == GraspType::squeezing &&
           std::abs(c.evaluation.opening_px - 50.0) < 3.0;
  });
  CHECK(across_wall);
  CHECK(result.candidates.front().evaluation.gamma_px < 3.0);
}

TEST_CASE("an L shape is grasped across an arm, on a line through the centroid", "[search]") {
  const auto object = test::polygon({{100, 100}, {160, 100}, {160, 240}, {300, 240}, {300, 300}, {100, 300}});
  const SearchParams params = test::params_for(100.0);
  const auto result = search(object, params);
  check_selected(object, result, params);
  const GraspEvaluation& best = result.candidates.front().evaluation;
  CHECK(best.type == GraspType::squeezing);
  CHECK(best.opening_px == Approx(60.0).margin(2.0));  // the width of either arm
  CHECK(best.gamma_px < 5.0);
  CHECK(best.failing == 0);
}

TEST_CASE("a plate wider than the opening is grasped inside its hole", "[search]") {
  // Walls 100 and 120 px wide, a hole 100 x 60 px: with a 90 px opening only the hole's long
  // sides can be grasped (an expansion grasp).
  cv::Mat image = test::blank();
  cv::rectangle(image, cv::Rect(50, 50, 300, 300), 255, cv::FILLED);
  cv::rectangle(image, cv::Rect(150, 170, 100, 60), 0, cv::FILLED);
  const auto object = test::describe(image);
  const SearchParams params = test::params_for(90.0);
  const auto result = search(object, params);
  check_selected(object, result, params);
  CHECK(result.best->location1().contour == 1);
  CHECK(result.best->location2().contour == 1);
  CHECK(result.best->type() == GraspType::expansion);
  CHECK(result.candidates.front().evaluation.failing == 0);
}

TEST_CASE("a triangle has no stable two-finger grasp", "[search]") {
  const auto object = test::polygon({{200, 60}, {339, 300}, {61, 300}});  // equilateral
  const auto result = search(object, test::params_for(400.0));
  CHECK(!result.regions.empty());
  CHECK(result.status == SearchStatus::no_compatible_pair);
  CHECK_THAT(result.reason, Catch::Contains("no two with opposed normals"));
  CHECK(!result.best);
  CHECK(result.candidates.empty());
}

TEST_CASE("a gripper too small for the object finds nothing feasible", "[search]") {
  const auto object = test::rectangle({100, 100, 200, 80});
  const auto result = search(object, test::params_for(40.0));
  CHECK(result.status == SearchStatus::none_feasible);
  CHECK_THAT(result.reason, Catch::Contains("[0.000000, 40.000000] px"));
  CHECK(!result.best);
  CHECK(!result.candidates.empty());  // still listed, infeasible
}

TEST_CASE("exhaustive refinement is never worse than the neighbourhood of the centres", "[search]") {
  const auto object = test::polygon({{80, 120}, {300, 90}, {320, 200}, {250, 300}, {90, 280}});
  SearchParams params = test::params_for(300.0);
  const auto fast = search(object, params);
  params.exhaustive_refinement = true;
  const auto exhaustive = search(object, params);
  REQUIRE(fast.status == exhaustive.status);
  REQUIRE(fast.candidates.size() == exhaustive.candidates.size());
  if (fast.status == SearchStatus::ok)
    CHECK(!better(fast.candidates.front().evaluation, exhaustive.candidates.front().evaluation));
}

TEST_CASE("search parameters out of range are refused with the parameter's name", "[search]") {
  SearchParams params;
  params.max_region_turn_deg = 0.0;
  CHECK_THROWS_WITH(GraspSearcher(params), Catch::Contains("max_region_turn_deg"));
  params = {};
  params.min_region_points = 0;
  CHECK_THROWS_WITH(GraspSearcher(params), Catch::Contains("min_region_points"));
  params = {};
  params.evaluation.gripper.finger_width_px = -1.0;
  CHECK_THROWS_WITH(GraspSearcher(params), Catch::Contains("finger_width_px"));
}

