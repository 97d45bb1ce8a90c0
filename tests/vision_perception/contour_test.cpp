// Contour conventions and indexing (thesis §4.2.4, §4.5): clockwise on the screen, location
// <-> RRP coordinates, m-sampling, lengths and Gaussian smoothing.
#include <cmath>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include <catch2/catch.hpp>

#include "agarre/vision/contour.hpp"
#include "agarre/vision/contour_smoother.hpp"

using namespace agarre::vision;

namespace {

Contour contour_of(int points) {
  Contour c;
  for (int i = 0; i < points; ++i) c.points.emplace_back(i, 0);
  return c;
}

}  // namespace

TEST_CASE("clockwise on the screen (v down) means a positive shoelace sum", "[contour]") {
  // From the top-left corner: right along the top, then down the right side.
  const std::vector<cv::Point2d> clockwise = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<cv::Point2d> counter = {{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  CHECK(signed_area(clockwise) == 1.0);
  CHECK(signed_area(counter) == -1.0);
  Contour c;
  c.points = clockwise;
  CHECK(is_clockwise(c));
  c.points = counter;
  CHECK_FALSE(is_clockwise(c));
}

TEST_CASE("m-sampling keeps every m-th point as a reference point", "[contour]") {
  Contour c = contour_of(10);
  set_m_samples(c, 3);
  CHECK(c.reference_indices == std::vector<int>{0, 3, 6, 9});
  CHECK(c.reference_count() == 4);
  CHECK(c.reference_span(0) == 3);
  CHECK(c.reference_span(3) == 1);  // the last reference point closes the contour alone
  CHECK(c.reference_point(2) == cv::Point2d(6, 0));
  CHECK(has_valid_references(c));
  for (int m = 1; m <= 12; ++m) {
    set_m_samples(c, m);
    CHECK(c.reference_count() == (10 + m - 1) / m);
    int covered = 0;
    for (int r = 0; r < c.reference_count(); ++r) covered += c.reference_span(r);
    CHECK(covered == 10);
  }
}

TEST_CASE("location and RRP coordinates convert both ways", "[contour]") {
  Contour c = contour_of(10);
  set_m_samples(c, 3);
  CHECK(to_reference_position(c, 4) == ReferencePosition{1, 1});
  CHECK(to_reference_position(c, 9) == ReferencePosition{3, 0});
  CHECK(to_point_index(c, {2, 2}) == 8);
  for (int p = 0; p < c.point_count(); ++p) {
    const auto position = to_reference_position(c, p);
    REQUIRE(position);
    CHECK(to_point_index(c, *position) == p);
  }
  for (int r = 0; r < c.reference_count(); ++r) {
    for (int i = 0; i < c.reference_span(r); ++i) {
      const auto point = to_point_index(c, {r, i});
      REQUIRE(point);
      CHECK(to_reference_position(c, *point) == ReferencePosition{r, i});
    }
  }
}

TEST_CASE("points before the first reference point belong to the last one", "[contour]") {
  Contour c = contour_of(10);
  c.reference_indices = {2, 5, 8};  // e.g. polygon vertices that do not start at P = 0
  REQUIRE(has_valid_references(c));
  CHECK(c.reference_span(2) == 4);  // 8, 9, 0, 1
  CHECK(to_reference_position(c, 0) == ReferencePosition{2, 2});
  CHECK(to_reference_position(c, 1) == ReferencePosition{2, 3});
  CHECK(to_point_index(c, {2, 3}) == 1);
  for (int p = 0; p < c.point_count(); ++p) CHECK(to_point_index(c, *to_reference_position(c, p)) == p);
}

TEST_CASE("coordinates that name no point give nothing", "[contour]") {
  Contour c = contour_of(10);
  set_m_samples(c, 3);
  CHECK_FALSE(to_reference_position(c, -1));
  CHECK_FALSE(to_reference_position(c, 10));
  CHECK_FALSE(to_point_index(c, {4, 0}));
  CHECK_FALSE(to_point_index(c, {-1, 0}));
  CHECK_FALSE(to_point_index(c, {0, 3}));  // Interp beyond the span of Ref 0
  CHECK_FALSE(to_point_index(c, {3, 1}));
  CHECK_FALSE(to_point_index(c, {1, -1}));
  c.reference_indices.clear();
  CHECK_FALSE(to_reference_position(c, 0));
  CHECK_FALSE(has_valid_references(c));
  c.reference_indices = {0, 5, 5};
  CHECK_FALSE(has_valid_references(c));
  c.reference_indices = {0, 10};
  CHECK_FALSE(has_valid_references(c));
}

TEST_CASE("the m-sampled polygon is never longer than the full contour", "[contour]") {
  Contour c;
  for (int i = 0; i < 100; ++i) {
    const double a = 2.0 * CV_PI * i / 100.0;
    c.points.emplace_back(std::round(40.0 * std::cos(a)), std::round(40.0 * std::sin(a)));
  }
  const double full = closed_length(c.points);
  for (int m = 1; m <= 6; ++m) {
    set_m_samples(c, m);
    CHECK(reference_length(c) <= full + 1e-9);
  }
  set_m_samples(c, 1);
  CHECK(reference_length(c) == Approx(full));
  CHECK(closed_length(std::vector<cv::Point2d>{{0, 0}, {3, 0}, {3, 4}}) == Approx(12.0));
}

TEST_CASE("Gaussian smoothing of a closed contour wraps round its ends", "[contour]") {
  // A 20 x 10 rectangle's boundary, one point per pixel step.
  std::vector<cv::Point> raw;
  for (int u = 0; u < 20; ++u) raw.emplace_back(u, 0);
  for (int v = 0; v < 10; ++v) raw.emplace_back(20, v);
  for (int u = 20; u > 0; --u) raw.emplace_back(u, 10);
  for (int v = 10; v > 0; --v) raw.emplace_back(0, v);
  std::vector<cv::Point2d> smoothed;

  ContourSmoother none(0.0);
  none.smooth(raw, smoothed);
  REQUIRE(smoothed.size() == raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) CHECK(smoothed[i] == cv::Point2d(raw[i]));

  ContourSmoother gaussian(1.5);
  gaussian.smooth(raw, smoothed);
  REQUIRE(smoothed.size() == raw.size());
  // A symmetric kernel keeps straight stretches straight and the centroid of the points in place.
  CHECK(smoothed[10].x == Approx(10.0));
  CHECK(smoothed[10].y == Approx(0.0).margin(1e-12));
  const cv::Point2d mean_raw =
      std::accumulate(raw.begin(), raw.end(), cv::Point2d(), [](cv::Point2d sum, cv::Point p) { return sum + cv::Point2d(p); }) *
      (1.0 / raw.size());
  const cv::Point2d mean_smoothed =
      std::accumulate(smoothed.begin(), smoothed.end(), cv::Point2d()) * (1.0 / smoothed.size());
  CHECK(mean_smoothed.x == Approx(mean_raw.x));
  CHECK(mean_smoothed.y == Approx(mean_raw.y));
  // Corners are cut: the point at the top-left corner (index 0) moves inside, wrapping round
  // to the left side's points at the end of the list.
  CHECK(smoothed[0].x > 0.2);
  CHECK(smoothed[0].y > 0.2);
  CHECK(smoothed[0].x == Approx(smoothed[0].y));
}

TEST_CASE("contours shorter than the smoothing kernel wrap round several times", "[contour]") {
  const std::vector<cv::Point> raw = {{0, 0}, {1, 0}, {1, 1}};
  ContourSmoother wide(2.0);  // kernel of 13 points over 3
  std::vector<cv::Point2d> smoothed;
  wide.smooth(raw, smoothed);
  // The weights of the 13-point kernel, folded onto the 3 points of the periodic signal.
  const cv::Mat kernel = cv::getGaussianKernel(13, 2.0, CV_64F);
  double w[3] = {0, 0, 0};
  for (int k = -6; k <= 6; ++k) w[((k % 3) + 3) % 3] += kernel.at<double>(k + 6);
  const cv::Point2d expected = cv::Point2d(raw[0]) * w[0] + cv::Point2d(raw[1]) * w[1] + cv::Point2d(raw[2]) * w[2];
  CHECK(smoothed[0].x == Approx(expected.x));
  CHECK(smoothed[0].y == Approx(expected.y));
  CHECK_THROWS_WITH(ContourSmoother(-1.0), "smoothing_sigma must be in [0, 64] contour points, got -1");
}
