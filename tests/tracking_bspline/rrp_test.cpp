// RRP coordinates on the samples of a B-spline (§4.4.5, §4.5, §5.3.1): round trips, and the
// translation of grasp points by a rigidly moved spline.
#include <cmath>

#include <catch2/catch.hpp>

#include "agarre/grasp/grasp_description.hpp"
#include "agarre/tracking/bspline_rrp.hpp"
#include "agarre/tracking/bspline_setup.hpp"
#include "shapes.hpp"

namespace agarre::tracking {

namespace {
double distance(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }
}  // namespace

TEST_CASE("the sampled contour has the samples as reference points", "[rrp]") {
  const ClosedBSpline spline = test::lobed_spline({200, 200}, 100, 3, 0.3, 12);
  const SplineSampling sampling{50, 3};
  const vision::Contour contour = sampled_contour(spline, sampling);
  REQUIRE(contour.point_count() == 150);
  REQUIRE(contour.reference_count() == 50);
  CHECK(vision::has_valid_references(contour));
  CHECK(vision::is_clockwise(contour));
  for (int ref = 0; ref < 50; ++ref) CHECK(distance(contour.reference_point(ref), spline.point_at(ref / 50.0)) < 1e-12);
  // Interpolated points lie on the chord to the next sample.
  const cv::Point2d a = contour.reference_point(7), b = contour.reference_point(8);
  CHECK(distance(*point_of(contour, {7, 1}), a + (b - a) / 3.0) < 1e-12);
}

TEST_CASE("P -> (Ref, Interp) -> point round-trips on the sampled contour", "[rrp]") {
  const ClosedBSpline spline = test::lobed_spline({200, 200}, 100, 5, 0.25, 15);
  const vision::Contour contour = sampled_contour(spline, {64, 4});
  for (int p = 0; p < contour.point_count(); ++p) {
    const auto position = nearest_reference_position(contour, contour.points[p]);
    REQUIRE(position);
    CHECK(position->ref == p / 4);
    CHECK(position->interp == p % 4);
    CHECK(distance(*point_of(contour, *position), contour.points[p]) == 0.0);
  }
  CHECK(!point_of(contour, {64, 0}));  // no such reference point
  CHECK(!point_of(contour, {3, 4}));   // Interp outside the span
  CHECK(!nearest_reference_position(vision::Contour{}, {0, 0}));
}

TEST_CASE("RRP coordinates carry points with a rigidly moved spline", "[rrp]") {
  const ClosedBSpline before = test::lobed_spline({200, 200}, 100, 3, 0.3, 12);
  const SplineSampling sampling{100, 4};
  const vision::Contour contour = sampled_contour(before, sampling);
  const cv::Point2d p1 = contour.points[37], p2 = contour.points[250];
  for (const Similarity& motion : {Similarity::about({200, 200}, 1.0, 0.0, {30, -12}),
                                   Similarity::about({200, 200}, 1.25, 0.6, {-10, 5}),
                                   Similarity::about({150, 220}, 0.8, -2.5, {4, 40})}) {
    ClosedBSpline after = before;
    after.transform(motion.linear(), motion.translation);
    const auto moved = translate_points(before, after, sampling, p1, p2);
    REQUIRE(moved);
    CHECK(distance(moved->first, motion.apply(p1)) < 1e-9);
    CHECK(distance(moved->second, motion.apply(p2)) < 1e-9);
  }
  const ClosedBSpline other = test::lobed_spline({200, 200}, 100, 3, 0.3, 10);
  CHECK(!translate_points(before, other, sampling, p1, p2));  // not the same spline moved
}

TEST_CASE("a grasp described on the spline samples translates through GraspDescription", "[rrp]") {
  // The object, its spline from the set-up, and the same object moved by a similarity.
  const ClosedBSpline shape = test::lobed_spline({200, 200}, 90, 3, 0.3, 12);
  const Similarity motion = Similarity::about({200, 200}, 1.1, 0.4, {12, -6});
  ClosedBSpline moved_shape = shape;
  moved_shape.transform(motion.linear(), motion.translation);
  const vision::ObjectDescription first = test::describe(test::render(shape, {420, 420}, 255, 0));
  const vision::ObjectDescription second = test::describe(test::render(moved_shape, {420, 420}, 255, 0));
  const SetupResult setup = set_up_bspline(first.external());
  REQUIRE(setup.ok);
  ClosedBSpline tracked = setup.spline;
  tracked.transform(motion.linear(), motion.translation);  // what an exact tracker would give

  const SplineSampling sampling{120, 3};
  const grasp::GripperModel gripper{10.0, 0.0, 400.0};
  const auto grasp = grasp::GraspDescription::from_rrp(with_spline_contour(first, setup.spline, sampling), gripper,
                                                       {0, 10, 1}, {0, 70, 2});
  REQUIRE(grasp);
  const auto translated = grasp::GraspDescription::from_rrp(with_spline_contour(second, tracked, sampling), gripper,
                                                            grasp->rrp1(), grasp->rrp2());
  REQUIRE(translated);
  CHECK(distance(translated->point1(), motion.apply(grasp->point1())) < 1e-9);
  CHECK(distance(translated->point2(), motion.apply(grasp->point2())) < 1e-9);
  // The points are on the chords between samples, a sagitta away from the spline.
  CHECK(max_distance_to_spline({translated->point1(), translated->point2()}, tracked) < 0.1);
  CHECK(translated->type() == grasp->type());
}

}  // namespace agarre::tracking
