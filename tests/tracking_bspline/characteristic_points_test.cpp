// Characteristic points from the k-cosine (§4.4.2): convexities, concavities, inflexion
// points, and the selection rules.
#include "agarre/tracking/characteristic_points.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "shapes.hpp"

namespace agarre::tracking {

namespace {
int count_of(const std::vector<CharacteristicPoint>& points, CharacteristicType type) {
  return static_cast<int>(std::count_if(points.begin(), points.end(), [&](const auto& p) { return p.type == type; }));
}
}  // namespace

TEST_CASE("a rectangle has four convexities and nothing else", "[characteristic]") {
  cv::Mat image = cv::Mat::zeros(300, 400, CV_8UC1);
  cv::rectangle(image, cv::Rect(50, 60, 250, 150), 255, cv::FILLED);
  const vision::Contour contour = test::describe(image).external();
  const auto points = characteristic_points(contour, {});
  CHECK(count_of(points, CharacteristicType::convexity) == 4);
  CHECK(count_of(points, CharacteristicType::concavity) == 0);
  CHECK(count_of(points, CharacteristicType::inflexion) == 0);
  for (const CharacteristicPoint& p : points) {
    const cv::Point2d q = contour.points[p.index];
    const double to_corner =
        std::min(std::abs(q.x - 50), std::abs(q.x - 299)) + std::min(std::abs(q.y - 60), std::abs(q.y - 209));
    CHECK(to_corner < 4.0);
  }
}

TEST_CASE("a lobed shape alternates convexities and concavities with inflexions between", "[characteristic]") {
  const ClosedBSpline spline = test::lobed_spline({200, 200}, 110, 4, 0.35, 16);
  const vision::Contour contour = test::describe(test::render(spline, {400, 400}, 255, 0)).external();
  const auto points = characteristic_points(contour, {});
  CHECK(count_of(points, CharacteristicType::convexity) == 4);
  CHECK(count_of(points, CharacteristicType::concavity) == 4);
  CHECK(count_of(points, CharacteristicType::inflexion) == 8);
  // Contour order, and an inflexion between every convexity and concavity.
  for (std::size_t i = 0; i + 1 < points.size(); ++i) CHECK(points[i].index < points[i + 1].index);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto type = points[i].type, next = points[(i + 1) % points.size()].type;
    if (type != CharacteristicType::inflexion) CHECK(next == CharacteristicType::inflexion);
  }
  // Each single concavity between two inflexion points is skipped.
  const auto knots = select_knots(points);
  CHECK(knots.size() == 12);
  CHECK(count_of(knots, CharacteristicType::concavity) == 0);
}

TEST_CASE("a run of concavities is kept, a single one is skipped", "[characteristic]") {
  using T = CharacteristicType;
  const std::vector<CharacteristicPoint> points{{0, T::convexity},  {10, T::inflexion}, {20, T::concavity},
                                                {30, T::inflexion}, {40, T::convexity}, {50, T::inflexion},
                                                {60, T::concavity}, {70, T::concavity}, {80, T::inflexion}};
  const auto knots = select_knots(points);
  std::vector<int> indices;
  for (const auto& k : knots) indices.push_back(k.index);
  CHECK(indices == std::vector<int>{0, 10, 30, 40, 50, 60, 70, 80});
}

TEST_CASE("noise ripples on a disk merge into at most one convexity", "[characteristic]") {
  const vision::Contour contour =
      test::describe(test::render(test::lobed_spline({200, 200}, 120, 1, 0.0, 12), {400, 400}, 255, 0)).external();
  CHECK(characteristic_points(contour, {}).size() <= 1);
  CharacteristicParams no_merging;
  no_merging.min_prominence_deg = 0.0;
  CHECK(characteristic_points(contour, no_merging).size() > 4);  // what the merging removes
}

TEST_CASE("the signed turn is positive on convex and negative on concave pieces", "[characteristic]") {
  const ClosedBSpline spline = test::l_spline({200, 200}, 120);
  const vision::Contour contour = test::describe(test::render(spline, {400, 400}, 255, 0)).external();
  const std::vector<double> turn = signed_turn_deg(contour, 10);
  REQUIRE(turn.size() == contour.points.size());
  // The L's inner corner is at (176, 224) (centre + 120 * (-0.2, 0.2)); its outer corners turn the other way.
  int inner = 0, outer = 0;
  double inner_d = 1e9, outer_d = 1e9;
  for (int i = 0; i < contour.point_count(); ++i) {
    const double di = std::hypot(contour.points[i].x - 176, contour.points[i].y - 224);
    const double dout = std::hypot(contour.points[i].x - 320, contour.points[i].y - 320);
    if (di < inner_d) inner_d = di, inner = i;
    if (dout < outer_d) outer_d = dout, outer = i;
  }
  CHECK(turn[inner] < -30.0);
  CHECK(turn[outer] > 20.0);
}

}  // namespace agarre::tracking
