// The target generator filter (thesis §6.4, algorithm 6.2): the target on the hand-computed
// scene, the feasibility tests (§6.4.4) with an infeasible too-wide grasp and an unobservable
// target, and the rule of §6.4 (recompute on a new grasp, hold while tracking).
#include <catch2/catch.hpp>

#include "agarre/control/servo_target_from_generator.hpp"
#include "agarre/control/target_generator.hpp"
#include "target_scene.hpp"

using namespace agarre;
using namespace agarre::control;
using Catch::Matchers::Contains;

namespace {

TargetGenerator scene_generator() { return TargetGenerator(testing::sim_head(), testing::scene_landmark()); }

TargetGeneratorInput input(const testing::ObjectViews& v, GraspTrackingStatus status) { return {v.view, status}; }

constexpr double kF = 2000.0 / 3.0;  // fx = fy, px

}  // namespace

TEST_CASE("the scene's target grasp points and bounding box in both images, feasible") {
  TargetGenerator g = scene_generator();
  const auto v = testing::observe(testing::scene_object());
  const TargetGeneratorOutput& out = g.step(input(*v, GraspTrackingStatus::new_grasp));
  REQUIRE(out.status == TargetStatus::computed);
  REQUIRE(out.has_target);
  // P_g1* = (0.045, 0.05, 0.2), P_g2* = (0.015, 0.05, 0.2) in the left frame; X - 0.06 in the right.
  CHECK(out.left.grasp[0].pixel.u_px == Approx(319.5 + kF * 0.045 / 0.2));
  CHECK(out.left.grasp[0].pixel.v_px == Approx(239.5 + kF * 0.05 / 0.2));
  CHECK(out.left.grasp[1].pixel.u_px == Approx(319.5 + kF * 0.015 / 0.2));
  CHECK(out.right.grasp[0].pixel.u_px == Approx(319.5 + kF * -0.015 / 0.2));
  CHECK(out.right.grasp[1].pixel.u_px == Approx(319.5 + kF * -0.045 / 0.2));
  CHECK(out.right.grasp[1].pixel.v_px == Approx(239.5 + kF * 0.05 / 0.2));
  // The box: P_bb1* = (0.05, 0.06), P_bb2* = (0.05, 0.01), P_bb3* = (0, 0.01), P_bb4* = (0, 0.06).
  CHECK(out.left.box[0].pixel.u_px == Approx(319.5 + kF * 0.25));
  CHECK(out.left.box[1].pixel.v_px == Approx(239.5 + kF * 0.05));
  CHECK(out.left.box[2].pixel.u_px == Approx(319.5));
  CHECK(out.right.box[3].pixel.u_px == Approx(319.5 + kF * -0.3));
  CHECK(out.feasibility.grasp_size_ok);
  CHECK(out.feasibility.observable);
  CHECK(out.feasibility.feasible());
  CHECK(out.feasibility.reasons.empty());

  const std::optional<ServoTarget> servo = servo_target_from(out);
  REQUIRE(servo);
  CHECK(servo->feasible);
  CHECK(servo->point_count == 2);
  CHECK(servo->points[0].left_depth_m == Approx(0.2));
  CHECK(servo->points[1].right_depth_m == Approx(0.2));
  CHECK(servo->points[1].pixels.left == out.left.grasp[1].pixel);
}

TEST_CASE("a grasp wider than the landmark is infeasible, and says so") {
  TargetGenerator g = scene_generator();
  testing::PlanarObject wide = testing::rectangle(-0.03, 0.03, -0.01, 0.03);
  wide.g1 = {-0.025, 0.0};
  wide.g2 = {0.025, 0.0};
  const auto v = testing::observe(wide);
  const TargetGeneratorOutput& out = g.step(input(*v, GraspTrackingStatus::new_grasp));
  REQUIRE(out.has_target);
  CHECK_FALSE(out.feasibility.grasp_size_ok);
  CHECK(out.feasibility.observable);
  CHECK_FALSE(out.feasibility.feasible());
  REQUIRE(out.feasibility.reasons.size() == 1);
  CHECK_THAT(out.feasibility.reasons[0], Contains("the grasp is 50 mm wide, wider than the landmark segment (40 mm"));
  CHECK_FALSE(servo_target_from(out)->feasible);
}

TEST_CASE("an object too tall to be seen whole at the target is unobservable, and says which corners") {
  TargetGenerator g = scene_generator();
  // h_bb = 0.2 m: at 20 cm the box reaches Y = 0.06 - 0.2, v = 239.5 + 666.7 (-0.7) < 0.
  const auto v = testing::observe(testing::rectangle(-0.02, 0.03, -0.01, 0.19));
  const TargetGeneratorOutput& out = g.step(input(*v, GraspTrackingStatus::new_grasp));
  REQUIRE(out.has_target);
  CHECK(out.feasibility.grasp_size_ok);
  CHECK_FALSE(out.feasibility.observable);
  REQUIRE(out.feasibility.reasons.size() == 4);  // P_bb2* and P_bb3* in both images
  CHECK_THAT(out.feasibility.reasons[0], Contains("target bounding box corner P_bb2* projects outside the left image"));
  CHECK_THAT(out.feasibility.reasons[0], Contains("the image is 640x480"));
  CHECK_THAT(out.feasibility.reasons[3], Contains("P_bb3* projects outside the right image"));
}

TEST_CASE("the rule of §6.4: computed on a new grasp, held while tracked, dropped with the grasp") {
  TargetGenerator g = scene_generator();
  const auto first = testing::observe(testing::scene_object());
  testing::PlanarObject moved = testing::scene_object();
  moved.angle_deg = 50.0;
  moved.origin_left_m.x() += 0.01;
  const auto second = testing::observe(moved);

  REQUIRE(g.step(input(*first, GraspTrackingStatus::new_grasp)).status == TargetStatus::computed);
  const vision::Pixel computed = g.output().left.grasp[0].pixel;

  // Tracked (or unstable): the same target, whatever the grasp does meanwhile.
  CHECK(g.step(input(*second, GraspTrackingStatus::tracked)).status == TargetStatus::held);
  CHECK(g.output().left.grasp[0].pixel == computed);
  CHECK(g.step(input(*second, GraspTrackingStatus::unstable)).status == TargetStatus::held);

  // A grasp from the tracking window is a new grasp: recomputed.
  CHECK(g.step(input(*second, GraspTrackingStatus::recovered_from_window)).status == TargetStatus::computed);
  // Target grasp points depend on the grasp's size and the object's extent, not on where the
  // object is now: the same object moved gives the same target.
  CHECK(g.output().left.grasp[0].pixel.u_px == Approx(computed.u_px).margin(1e-6));

  // No grasp: no target; a tracked grasp then gets one computed (none was computed for it yet).
  CHECK(g.step(input(*second, GraspTrackingStatus::none)).status == TargetStatus::no_grasp);
  CHECK_FALSE(g.output().has_target);
  CHECK_FALSE(servo_target_from(g.output()));
  CHECK(g.step(input(*first, GraspTrackingStatus::tracked)).status == TargetStatus::computed);

  // A new grasp whose target cannot be computed fails, and holds nothing stale.
  testing::ObjectViews broken = *first;
  broken.view.left_contour = {};
  const TargetGeneratorOutput& failed = g.step(input(broken, GraspTrackingStatus::new_grasp));
  CHECK(failed.status == TargetStatus::failed);
  CHECK_FALSE(failed.has_target);
  CHECK_THAT(failed.error, Contains("no object contour in the left image"));
}

TEST_CASE("tracking status names are the grasp tracker's") {
  CHECK(parse_grasp_tracking_status("new") == GraspTrackingStatus::new_grasp);
  CHECK(parse_grasp_tracking_status("recovered_from_window") == GraspTrackingStatus::recovered_from_window);
  CHECK(parse_grasp_tracking_status("tracked") == GraspTrackingStatus::tracked);
  CHECK(parse_grasp_tracking_status("unstable") == GraspTrackingStatus::unstable);
  CHECK(parse_grasp_tracking_status("none") == GraspTrackingStatus::none);
  CHECK_FALSE(parse_grasp_tracking_status("lost"));
  for (const auto s : {GraspTrackingStatus::none, GraspTrackingStatus::new_grasp, GraspTrackingStatus::tracked})
    CHECK(parse_grasp_tracking_status(to_string(s)) == s);
}

TEST_CASE("a landmark that cannot be recovered is refused when the generator is made") {
  LandmarkImage bad = testing::scene_landmark();
  std::swap(bad.left, bad.right);
  CHECK_THROWS_WITH(TargetGenerator(testing::sim_head(), bad),
                    Contains("target generator: the landmark cannot be recovered in the left camera"));
  vision::StereoHead no_baseline = testing::sim_head();
  no_baseline.baseline_m = 0.0;
  CHECK_THROWS_WITH(TargetGenerator(no_baseline, testing::scene_landmark()), Contains("unusable stereo head"));
}

TEST_CASE("observability_margin_px lets a box corner a few pixels out count as observable, not a far one") {
  // The object's box reaches a few pixels above the top of both images at the target.
  const auto near = testing::observe(testing::rectangle(-0.02, 0.03, -0.01, 0.125));
  const auto far = testing::observe(testing::rectangle(-0.02, 0.03, -0.01, 0.19));
  TargetGenerator thesis = scene_generator();
  const TargetGeneratorOutput& strict = thesis.step(input(*near, GraspTrackingStatus::new_grasp));
  REQUIRE(strict.has_target);
  CHECK_FALSE(strict.feasibility.observable);
  const double v = strict.left.box[1].pixel.v_px;
  INFO("P_bb2* at v = " << v << " px");
  REQUIRE(v < -0.5);
  REQUIRE(v > -12.0);
  TargetGenerator tolerant(testing::sim_head(), testing::scene_landmark(), 180.0, 12.0);
  CHECK(tolerant.step(input(*near, GraspTrackingStatus::new_grasp)).feasibility.observable);
  const TargetGeneratorOutput& still = tolerant.step(input(*far, GraspTrackingStatus::new_grasp));
  CHECK_FALSE(still.feasibility.observable);
  REQUIRE_FALSE(still.feasibility.reasons.empty());
  CHECK_THAT(still.feasibility.reasons[0], Contains("(observability_margin_px 12)"));
  CHECK_THROWS_WITH(TargetGenerator(testing::sim_head(), testing::scene_landmark(), 180.0, -1.0),
                    Contains("observability_margin_px"));
}
