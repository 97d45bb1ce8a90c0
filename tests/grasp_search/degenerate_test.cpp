// Degenerate input (issue 4): empty, tiny, self-touching, collinear and nearly empty contours
// give a clear status, finite numbers and no crash, in the search and the brute force alike.
#include <cmath>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/grasp/brute_force_search.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

bool finite(cv::Point2d p) { return std::isfinite(p.x) && std::isfinite(p.y); }

bool finite(const GraspEvaluation& e) {
  for (const double v : {e.alpha1_deg, e.alpha2_deg, e.beta1_deg, e.beta2_deg, e.gamma_px, e.opening_px, e.q_alpha,
                         e.q_beta, e.q_gamma, e.quality})
    if (!std::isfinite(v)) return false;
  return e.quality >= 0.0;
}

// Runs the search and the brute force; checks the result is NaN-free and self-consistent.
SearchStatus check_no_nan(const vision::ObjectDescription& object) {
  GraspSearcher searcher;
  SearchResult result;
  const SearchStatus status = searcher.search(object, result);
  CHECK(status == result.status);
  CHECK(result.reason.empty() == (status == SearchStatus::ok));
  CHECK(result.best.has_value() == (status == SearchStatus::ok));
  for (const GraspRegion& r : result.regions) CHECK(finite(r.inward_normal));
  for (const GraspCandidate& c : result.candidates) CHECK(finite(c.evaluation));
  if (result.best) {
    const RelativeLocation& r = result.best->relative();
    CHECK((std::isfinite(r.dist_c) && std::isfinite(r.angle_w_imin_deg) && std::isfinite(r.dist_gp1) &&
           std::isfinite(r.dist_gp2)));
  }
  const BruteForceResult brute = brute_force_search(object, searcher.params());
  if (brute.best) CHECK(finite(brute.best->evaluation));
  return status;
}

vision::ObjectDescription manual(std::vector<cv::Point2d> points, double area = 10.0) {
  vision::ObjectDescription object;
  vision::Contour contour;
  contour.points = std::move(points);
  if (!contour.points.empty()) vision::set_m_samples(contour, 3);
  object.contours.push_back(contour);
  object.moments = vision::silhouette_moments(area, {5, 5}, 1.0, 0.0, 1.0);
  return object;
}

}  // namespace

TEST_CASE("an object without contours or area is degenerate input", "[degenerate]") {
  CHECK(check_no_nan(vision::ObjectDescription{}) == SearchStatus::degenerate_input);
  CHECK(check_no_nan(manual({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 0.0)) == SearchStatus::degenerate_input);
}

TEST_CASE("nearly empty contours are too short for the finger", "[degenerate]") {
  CHECK(check_no_nan(manual({})) == SearchStatus::degenerate_input);
  CHECK(check_no_nan(manual({{3, 3}})) == SearchStatus::degenerate_input);
  CHECK(check_no_nan(manual({{3, 3}, {4, 3}})) == SearchStatus::degenerate_input);
  GraspSearcher searcher;
  SearchResult result;
  searcher.search(manual({{3, 3}, {4, 3}}), result);
  CHECK_THAT(result.reason, Catch::Contains("fewer than 11 points"));
}

TEST_CASE("a contour of one repeated point has no flat run", "[degenerate]") {
  CHECK(check_no_nan(manual(std::vector<cv::Point2d>(40, cv::Point2d(7, 7)))) == SearchStatus::no_regions);
}

TEST_CASE("collinear contours (a one-pixel line) give no stable grasp", "[degenerate]") {
  cv::Mat image = test::blank();
  cv::line(image, {100, 200}, {300, 200}, 255, 1);
  const SearchStatus status = check_no_nan(test::describe(image));
  CHECK(status != SearchStatus::ok);
}

TEST_CASE("tiny objects give a clear status", "[degenerate]") {
  cv::Mat image = test::blank();
  cv::rectangle(image, cv::Rect(100, 100, 5, 5), 255, cv::FILLED);
  const SearchStatus status = check_no_nan(test::describe(image));
  CHECK(status != SearchStatus::ok);
}

TEST_CASE("self-touching silhouettes are searched without trouble", "[degenerate]") {
  cv::Mat image = test::blank();
  cv::rectangle(image, cv::Rect(100, 100, 60, 60), 255, cv::FILLED);
  cv::rectangle(image, cv::Rect(160, 160, 60, 60), 255, cv::FILLED);  // touches at one corner pixel
  const auto object = test::describe(image);
  REQUIRE(object.moments.area_px2 == Approx(7200.0));
  CHECK(check_no_nan(object) == SearchStatus::ok);
  cv::Mat ring = test::blank();
  cv::circle(ring, {200, 200}, 60, 255, 1);  // a one-pixel ring: its two contours coincide
  check_no_nan(test::describe(ring));
}
