// k-torsion and k-cosine (thesis §5.2.7 step 1, eq. 5.2) on analytic contours; normals and the
// clockwise convention; the finger-width helpers.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>

#include "agarre/grasp/curvature.hpp"
#include "agarre/grasp/gripper.hpp"
#include "shapes.hpp"

using namespace agarre;
using namespace agarre::grasp;

namespace {

// n points on a circle, clockwise on the screen (angle increasing with v down), from (R, 0).
vision::Contour circle_contour(double radius, int n, cv::Point2d centre = {200, 200}) {
  vision::Contour contour;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    contour.points.push_back(centre + radius * cv::Point2d(std::cos(t), std::sin(t)));
  }
  vision::set_m_samples(contour, 3);
  return contour;
}

int index_nearest(const vision::Contour& contour, cv::Point2d target) {
  int best = 0;
  for (int i = 1; i < contour.point_count(); ++i)
    if (cv::norm(contour.points[i] - target) < cv::norm(contour.points[best] - target)) best = i;
  return best;
}

}  // namespace

TEST_CASE("k-torsion on a circle matches its closed form", "[curvature]") {
  const double radius = 40.0;
  const int n = 250, k = 6;
  const vision::Contour contour = circle_contour(radius, n);
  REQUIRE(vision::is_clockwise(contour));
  // Averages of the k points on either side: R (C, -+S), C and S the means of cos(j t), sin(j t).
  double c = 0, s = 0;
  for (int j = 1; j <= k; ++j) {
    c += std::cos(2.0 * std::numbers::pi * j / n) / k;
    s += std::sin(2.0 * std::numbers::pi * j / n) / k;
  }
  const double expected_deg = 2.0 * std::atan2(s, 1.0 - c) * 180.0 / std::numbers::pi;
  const PointGeometry g = point_geometry(contour, 0, k, CurvatureMeasure::k_torsion);
  REQUIRE(g.valid);
  CHECK(g.angle_deg == Approx(expected_deg).margin(1e-9));
  // Inward normal at (R, 0) from the centre: towards -u.
  CHECK(g.inward_normal.x == Approx(-1.0).margin(1e-9));
  CHECK(g.inward_normal.y == Approx(0.0).margin(1e-9));
  // k-cosine: the angle at p_i between p_{i-k} and p_{i+k} is pi - k t (inscribed angle).
  const PointGeometry cosine = point_geometry(contour, 0, k, CurvatureMeasure::k_cosine);
  CHECK(cosine.angle_deg == Approx(180.0 - 360.0 * k / n).margin(1e-9));
}

TEST_CASE("flat sides are 180 degrees and corners are near 90 on a rectangle", "[curvature]") {
  const auto object = test::rectangle({100, 100, 200, 80});
  const vision::Contour& contour = object.external();
  const int k = 5;
  for (const auto measure : {CurvatureMeasure::k_torsion, CurvatureMeasure::k_cosine}) {
    const PointGeometry top = point_geometry(contour, index_nearest(contour, {200, 100}), k, measure);
    CHECK(top.angle_deg > 179.0);
    CHECK(top.inward_normal.y == Approx(1.0).margin(1e-3));  // into the object, below the top side
    const PointGeometry right = point_geometry(contour, index_nearest(contour, {299, 140}), k, measure);
    CHECK(right.inward_normal.x == Approx(-1.0).margin(1e-3));
    const PointGeometry corner = point_geometry(contour, index_nearest(contour, {299, 179}), k, measure);
    CHECK(corner.angle_deg > 80.0);
    CHECK(corner.angle_deg < 110.0);  // the smoothing rounds the corner a little
  }
}

TEST_CASE("normals of a hole point into the material, away from the hole", "[curvature]") {
  const auto object = test::ring({200, 200}, 80, 40);
  REQUIRE(object.contours.size() == 2);
  const vision::Contour& hole = object.contours[1];
  REQUIRE(hole.internal);
  std::vector<PointGeometry> geometry;
  contour_geometry(hole, 5, CurvatureMeasure::k_torsion, geometry);
  REQUIRE(geometry.size() == hole.points.size());
  for (std::size_t i = 0; i < geometry.size(); ++i) {
    const cv::Point2d outward = hole.points[i] - cv::Point2d(200, 200);
    CHECK(geometry[i].inward_normal.dot(outward / cv::norm(outward)) > 0.95);
  }
  std::vector<PointGeometry> outer;
  contour_geometry(object.external(), 5, CurvatureMeasure::k_torsion, outer);
  for (std::size_t i = 0; i < outer.size(); ++i) {
    const cv::Point2d outward = object.external().points[i] - cv::Point2d(200, 200);
    CHECK(outer[i].inward_normal.dot(outward / cv::norm(outward)) < -0.95);
  }
}

TEST_CASE("contours shorter than 2k + 1 points get no geometry", "[curvature]") {
  std::vector<PointGeometry> geometry{PointGeometry{}};
  contour_geometry(circle_contour(3.0, 10), 5, CurvatureMeasure::k_torsion, geometry);
  CHECK(geometry.empty());
  contour_geometry(circle_contour(3.0, 11), 5, CurvatureMeasure::k_torsion, geometry);
  CHECK(geometry.size() == 11);
}

TEST_CASE("the finger width projects to pixels and gives k", "[curvature][gripper]") {
  CHECK(projected_width_px(0.02, 0.5, 800.0) == Approx(32.0));
  CHECK(k_from_finger_width(32.0) == 16);
  CHECK(k_from_finger_width(1.0) == 1);
  CHECK(k_from_finger_width(0.2) == 1);
  CHECK_THROWS_WITH(projected_width_px(0.02, 0.0, 800.0), Catch::Contains("depth"));
  CHECK_THROWS_WITH(projected_width_px(-1.0, 0.5, 800.0), Catch::Contains("finger width"));
  CHECK_THROWS_WITH(validate(GripperModel{10.0, 50.0, 40.0}), Catch::Contains("max_opening_px"));
}
