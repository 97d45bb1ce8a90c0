// The baseline grasps (plugins/mission/baselines) on synthetic objects: a rectangle and an L.
#include <catch2/catch.hpp>

#include <cmath>

#include "agarre/baselines/baseline_grasps.hpp"
#include "agarre/baselines/baseline_selection.hpp"

using namespace agarre;
using namespace agarre::baselines;

namespace {

// A polygon's boundary sampled every pixel, as contours come from the perception, with its
// moments computed from a fine raster.
vision::ObjectDescription object_of(const std::vector<cv::Point2d>& corners) {
  vision::ObjectDescription o;
  vision::Contour c;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const cv::Point2d a = corners[i];
    const cv::Point2d b = corners[(i + 1) % corners.size()];
    const int steps = static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y)));
    for (int s = 0; s < steps; ++s) c.points.push_back(a + (b - a) * (static_cast<double>(s) / steps));
  }
  c.reference_indices = {0};
  o.contours.push_back(c);
  double m00 = 0, m10 = 0, m01 = 0;
  std::vector<cv::Point2d> pixels;
  for (double v = 0.5; v < 400; v += 1.0)
    for (double u = 0.5; u < 400; u += 1.0)
      if (inside(c.points, {u, v})) pixels.push_back({u, v});
  for (const auto& p : pixels) {
    m00 += 1;
    m10 += p.x;
    m01 += p.y;
  }
  const cv::Point2d centroid{m10 / m00, m01 / m00};
  double mu20 = 0, mu11 = 0, mu02 = 0;
  for (const auto& p : pixels) {
    mu20 += (p.x - centroid.x) * (p.x - centroid.x);
    mu11 += (p.x - centroid.x) * (p.y - centroid.y);
    mu02 += (p.y - centroid.y) * (p.y - centroid.y);
  }
  o.moments = vision::silhouette_moments(m00, centroid, mu20, mu11, mu02);
  o.bounding_box = cv::Rect(0, 0, 400, 400);
  return o;
}

const std::vector<cv::Point2d> kRectangle{{100, 150}, {300, 150}, {300, 210}, {100, 210}};  // 200 x 60, centre (200, 180)

}  // namespace

TEST_CASE("geometry: orientation, inward normals and inside tests") {
  const auto o = object_of(kRectangle);
  const auto& ring = o.external().points;
  CHECK(inside(ring, {200, 180}));
  CHECK_FALSE(inside(ring, {50, 180}));
  // A point on the top edge (v = 150): inward is +v whatever the ring's direction.
  const int top = nearest_index(ring, {200, 150});
  const cv::Point2d n = inward_normal(ring, top, 5);
  CHECK(n.x == Approx(0).margin(1e-9));
  CHECK(n.y == Approx(1));
  std::vector<cv::Point2d> reversed(ring.rbegin(), ring.rend());
  CHECK(signed_area2(reversed) == Approx(-signed_area2(ring)));
  const cv::Point2d r = inward_normal(reversed, nearest_index(reversed, {200, 150}), 5);
  CHECK(r.y == Approx(1));
}

TEST_CASE("the naive grasp crosses a rectangle's short side through the centroid") {
  const auto o = object_of(kRectangle);
  grasp::GripperModel g;
  const BaselineResult r = naive_grasp(o, g);
  REQUIRE(r.pair);
  // The minimum-inertia axis is the long (u) one: the grasp line is vertical through u = 200.
  CHECK(r.pair->point1.x == Approx(200).margin(1.0));
  CHECK(r.pair->point2.x == Approx(200).margin(1.0));
  CHECK(std::abs(r.pair->point1.y - r.pair->point2.y) == Approx(60).margin(1.0));
  g.max_opening_px = 50;
  const BaselineResult narrow = naive_grasp(o, g);
  CHECK_FALSE(narrow.pair);
  CHECK(narrow.reason.find("outside the opening range") != std::string::npos);
}

TEST_CASE("the naive grasp of an L takes the outermost crossings") {
  // An L: its centroid lies in the material near the corner; the line leaves the silhouette on both sides.
  const auto o = object_of({{100, 100}, {140, 100}, {140, 260}, {260, 260}, {260, 300}, {100, 300}});
  const BaselineResult r = naive_grasp(o, grasp::GripperModel{});
  REQUIRE(r.pair);
  for (const cv::Point2d p : {r.pair->point1, r.pair->point2}) {
    const int i = nearest_index(o.external().points, p);
    CHECK(std::hypot(o.external().points[static_cast<std::size_t>(i)].x - p.x, o.external().points[static_cast<std::size_t>(i)].y - p.y) < 1e-9);
  }
  CHECK(r.pair->first.contour == 0);
}

TEST_CASE("the antipodal sampler finds a force-closure pair across a rectangle's width, near the centroid") {
  const auto o = object_of(kRectangle);
  AntipodalParams p;
  p.friction = 0.3;
  p.gripper.finger_width_px = 10;
  p.gripper.max_opening_px = 100;  // not the long way (200 px), also in force closure
  const BaselineResult r = antipodal_grasp(o, p);
  REQUIRE(r.pair);
  CHECK(r.candidates > 0);
  const cv::Point2d d = r.pair->point2 - r.pair->point1;
  // Force closure on parallel sides: the line is (nearly) normal to them, within atan(0.3).
  CHECK(std::abs(std::atan2(std::abs(d.x), std::abs(d.y))) <= std::atan(0.3) + 1e-9);
  CHECK(std::abs(0.5 * (r.pair->point1.x + r.pair->point2.x) - 200) < 25);
  // An opening below the width leaves nothing.
  p.gripper.max_opening_px = 55;
  const BaselineResult none = antipodal_grasp(o, p);
  CHECK_FALSE(none.pair);
  CHECK_FALSE(none.reason.empty());
}

TEST_CASE("the antipodal sampler leaves corners out: no diagonal pair on a square") {
  // On a square every diagonal pair of corners passes the cone test with normals averaged over
  // the corner; with corners left out only pairs across parallel sides remain.
  const auto o = object_of({{100, 100}, {180, 100}, {180, 180}, {100, 180}});
  AntipodalParams p;
  p.friction = 0.4;
  for (int trial = 0; trial < 2; ++trial) {
    const BaselineResult r = antipodal_grasp(o, p);
    REQUIRE(r.pair);
    const cv::Point2d d = r.pair->point2 - r.pair->point1;
    CHECK(std::min(std::abs(d.x), std::abs(d.y)) <= 0.4 * std::max(std::abs(d.x), std::abs(d.y)));
    p.stickiness = 0.0;
  }
}

TEST_CASE("the antipodal sampler keeps near its previous choice") {
  const auto o = object_of(kRectangle);
  AntipodalParams p;
  p.stickiness = 5.0;
  const std::pair<cv::Point2d, cv::Point2d> previous{{160, 150}, {160, 210}};
  const BaselineResult r = antipodal_grasp(o, p, &previous);
  REQUIRE(r.pair);
  CHECK(std::abs(r.pair->point1.x - 160) < 10);
}

TEST_CASE("a baseline pair becomes the grasp port's value, in the previous order") {
  const auto o = object_of(kRectangle);
  ContactPair pair = *naive_grasp(o, grasp::GripperModel{}).pair;
  const cv::Point2d first = pair.point1;
  order_like(pair, pair.point2, pair.point1);
  CHECK(pair.point2 == first);
  grasp::EvaluationParams params;
  std::string why;
  const auto selected = describe_pair(o, pair, params, why);
  REQUIRE(selected);
  CHECK(selected->point1 == pair.point1);
  CHECK(selected->location1 == pair.first);
  CHECK(selected->evaluation.opening_px == Approx(60).margin(1.5));
}
