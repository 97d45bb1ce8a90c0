// Grasp evaluation (thesis §5.2.6, §5.2.7 step 4, table 5.2): criteria, normalised quality,
// failing tests, feasibility, and the evaluation procedure on its own.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/grasp/grasp_evaluation.hpp"
#include "agarre/grasp/grasp_search.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

vision::LocationCoord nearest(const vision::ObjectDescription& object, int contour, cv::Point2d target) {
  const auto& points = object.contours[contour].points;
  int best = 0;
  for (int i = 1; i < static_cast<int>(points.size()); ++i)
    if (cv::norm(points[i] - target) < cv::norm(points[best] - target)) best = i;
  return {contour, best};
}

int failing_of(double a1, double a2, double b1, double b2, double g, const CriteriaThresholds& t) {
  return (a1 < t.alpha_deg) + (a2 < t.alpha_deg) + (std::abs(b1) > t.beta_deg) + (std::abs(b2) > t.beta_deg) +
         (g > t.gamma_px);
}

}  // namespace

TEST_CASE("the measurements of table 5.2 rank as in the thesis", "[evaluation]") {
  const CriteriaThresholds t;  // 160 deg, 10 deg, 25 px
  const QualityWeights w;
  struct Row {
    double a1, a2, b1, b2, g, thesis_quality;
  };
  const Row grasp1{178.315, 178.922, -14.0362, -15.4819, 79.9031, 2.14897};
  const Row grasp2{174.116, 178.756, -6.65943, 3.62148, 3.27951, 0.753267};
  const Row grasp3{175.487, 176.128, 3.82875, 1.41442, 53.0433, 0.991562};
  const auto q = [&](const Row& r) { return quality_values(r.a1, r.a2, r.b1, r.b2, r.g, t, w); };
  // Our normalisation (docs/grasp-search.md): each value over its threshold, averaged over the
  // two contacts, equal weights. Grasp 2: (5.884 + 1.244) / 40 + (6.659 + 3.621) / 20 + 3.280 / 25.
  CHECK(q(grasp2).quality == Approx(0.8234259).epsilon(1e-6));
  CHECK(q(grasp3).quality == Approx(2.5935155).epsilon(1e-6));
  CHECK(q(grasp1).quality == Approx(4.741104).epsilon(1e-6));
  // The order of the thesis (2, 3, 1) and its selection (grasp 2, no threshold exceeded).
  CHECK(q(grasp2).quality < q(grasp3).quality);
  CHECK(q(grasp3).quality < q(grasp1).quality);
  CHECK(grasp2.thesis_quality < grasp3.thesis_quality);
  CHECK(grasp3.thesis_quality < grasp1.thesis_quality);
  CHECK(failing_of(grasp2.a1, grasp2.a2, grasp2.b1, grasp2.b2, grasp2.g, t) == 0);
  CHECK(failing_of(grasp3.a1, grasp3.a2, grasp3.b1, grasp3.b2, grasp3.g, t) == 1);
  CHECK(failing_of(grasp1.a1, grasp1.a2, grasp1.b1, grasp1.b2, grasp1.g, t) == 3);
  // Always >= 0, 0 at the optimum, 1 per criterion at its threshold.
  CHECK(quality_values(180, 180, 0, 0, 0, t, w).quality == 0.0);
  CHECK(quality_values(160, 160, 10, -10, 25, t, w).quality == Approx(3.0));
  CHECK(quality_values(160, 160, 10, -10, 25, t, {2.0, 0.5, 0.0}).quality == Approx(2.5));
}

TEST_CASE("a grasp across a rectangle through its centroid is optimal", "[evaluation]") {
  const auto object = test::rectangle({100, 100, 200, 80});
  EvaluationParams params;
  params.gripper = {10.0, 0.0, 150.0};
  const auto top = nearest(object, 0, {199.5, 100});
  const auto bottom = nearest(object, 0, {199.5, 179});
  const auto e = evaluate_grasp(object, top, bottom, params);
  REQUIRE(e);
  CHECK(e->type == GraspType::squeezing);
  CHECK(e->alpha1_deg > 179.0);
  CHECK(e->alpha2_deg > 179.0);
  CHECK(std::abs(e->beta1_deg) < 1.0);
  CHECK(std::abs(e->beta2_deg) < 1.0);
  CHECK(e->gamma_px < 1.0);
  CHECK(e->opening_px == Approx(79.0).margin(0.5));
  CHECK(e->failing == 0);
  CHECK(e->feasible);
  CHECK(e->quality < 0.1);
  CHECK(e->quality >= 0.0);
}

TEST_CASE("an oblique grasp line gives both betas and gamma", "[evaluation]") {
  const auto object = test::rectangle({100, 100, 200, 80});
  EvaluationParams params;
  const auto top = nearest(object, 0, {180, 100});
  const auto bottom = nearest(object, 0, {220, 179});
  const auto e = evaluate_grasp(object, top, bottom, params);
  REQUIRE(e);
  const double expected_deg = std::atan2(40.0, 79.0) * 180.0 / std::numbers::pi;
  CHECK(std::abs(e->beta1_deg) == Approx(expected_deg).margin(0.5));
  CHECK(std::abs(e->beta2_deg) == Approx(expected_deg).margin(0.5));
  // Parallel sides: the line turns the same way from both normals (like grasp 1 of table 5.2).
  CHECK(e->beta1_deg * e->beta2_deg > 0.0);
  CHECK(e->failing == 2);  // beta1, beta2; gamma is about 0 (the line crosses the centroid)
  CHECK(e->gamma_px < 1.0);
  params.gripper.max_opening_px = 50.0;
  const auto narrow = evaluate_grasp(object, top, bottom, params);
  REQUIRE(narrow);
  CHECK(!narrow->feasible);
  CHECK(narrow->quality == Approx(e->quality));
}

TEST_CASE("points on opposite sides of a hole make an expansion grasp", "[evaluation]") {
  cv::Mat image = test::blank();
  cv::rectangle(image, cv::Rect(50, 50, 300, 300), 255, cv::FILLED);
  cv::rectangle(image, cv::Rect(150, 170, 100, 60), 0, cv::FILLED);
  const auto object = test::describe(image);
  REQUIRE(object.contours.size() == 2);
  const auto e = evaluate_grasp(object, nearest(object, 1, {200, 169}), nearest(object, 1, {200, 230}), {});
  REQUIRE(e);
  CHECK(e->type == GraspType::expansion);
  CHECK(std::abs(e->beta1_deg) < 1.0);
  CHECK(std::abs(e->beta2_deg) < 1.0);
  CHECK(e->failing == 0);
}

TEST_CASE("the evaluation refuses points that are not on the object", "[evaluation]") {
  const auto object = test::rectangle({100, 100, 200, 80});
  const EvaluationParams params;
  CHECK(!evaluate_grasp(object, {0, 0}, {0, 0}, params));                         // the same point
  CHECK(!evaluate_grasp(object, {0, 0}, {1, 0}, params));                         // no such contour
  CHECK(!evaluate_grasp(object, {0, 0}, {0, object.external().point_count()}, params));
  CHECK(!evaluate_grasp(object, {0, -1}, {0, 3}, params));
  EvaluationParams wrong;
  wrong.thresholds.beta_deg = 0.0;
  CHECK_THROWS_WITH(validate(wrong), Catch::Contains("beta_deg"));
  wrong = {};
  wrong.weights = {0.0, 0.0, 0.0};
  CHECK_THROWS_WITH(validate(wrong), Catch::Contains("weights"));
}

TEST_CASE("swapping the contacts gives the same evaluation", "[evaluation]") {
  const auto object = test::polygon({{80, 120}, {300, 90}, {320, 200}, {250, 300}, {90, 280}});
  const int n = object.external().point_count();
  for (int i = 0; i < n; i += 37) {
    for (int j = i + 11; j < n; j += 53) {
      const auto ab = evaluate_grasp(object, {0, i}, {0, j}, {});
      const auto ba = evaluate_grasp(object, {0, j}, {0, i}, {});
      REQUIRE(ab.has_value() == ba.has_value());
      if (!ab) continue;
      CHECK(ab->quality == ba->quality);
      CHECK(ab->gamma_px == ba->gamma_px);
      CHECK(ab->beta1_deg == ba->beta2_deg);
      CHECK(ab->type == ba->type);
      CHECK(ab->failing == ba->failing);
    }
  }
}
