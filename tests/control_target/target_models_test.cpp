// The target grasp and bounding-box models (thesis eqs. 6.7-6.17) and their inputs measured on
// the current view (algorithms 6.3 and 6.4), on the hand-computed scene of target_scene.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "agarre/control/target_bounding_box.hpp"
#include "agarre/control/target_grasp.hpp"
#include "agarre/control/target_measurement.hpp"
#include "agarre/vision/projection.hpp"
#include "target_scene.hpp"

using namespace agarre;
using namespace agarre::control;
using Catch::Matchers::Contains;

namespace {

LandmarkSegment scene_landmark_3d(vision::CameraSide side = vision::CameraSide::left) {
  return *recover_landmark(testing::sim_head(), testing::scene_landmark(), side).segment;
}

void check_vector(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance = 1e-12) {
  INFO("actual (" << actual.transpose() << "), expected (" << expected.transpose() << ")");
  CHECK((actual - expected).norm() < tolerance);
}

double cross_z(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

TEST_CASE("eqs. 6.7-6.9 and 6.10-6.11 on the scene's landmark") {
  const LandmarkSegment l = scene_landmark_3d();
  // P_gc* = (0.03, 0.06, 0.2) + 0.01 (0, -1, 0); P_g1* = P_gc* + 0.015 (1, 0, 0) for side = +1.
  const TargetGraspPoints t = target_grasp(l, {0.01, 0.03, 1});
  check_vector(t.centre_m, {0.03, 0.05, 0.2});
  check_vector(t.g1_m, {0.045, 0.05, 0.2});
  check_vector(t.g2_m, {0.015, 0.05, 0.2});
  const vision::Projection g1 = vision::project(testing::sim_head().left, t.g1_m);
  CHECK(g1.pixel.u_px == Approx(319.5 + 2000.0 / 3.0 * 0.225));  // 469.5
  CHECK(g1.pixel.v_px == Approx(239.5 + 2000.0 / 3.0 * 0.25));   // 406.17
  const TargetGraspPoints swapped = target_grasp(l, {0.01, 0.03, -1});
  check_vector(swapped.g1_m, {0.015, 0.05, 0.2});  // side -1: grasp point 1 on P_ln1's side
}

TEST_CASE("eqs. 6.12-6.15 on the scene's landmark") {
  const std::array<Eigen::Vector3d, 4> b = target_bounding_box(scene_landmark_3d(), {0.02, 0.03, 0.05, 1});
  check_vector(b[0], {0.05, 0.06, 0.2});  // P_bb1* = P_lnc + w1 V_ln
  check_vector(b[1], {0.05, 0.01, 0.2});  // P_bb2* = P_bb1* + h V_lnn
  check_vector(b[2], {0.00, 0.01, 0.2});  // P_bb3* = P_bb4* + h V_lnn
  check_vector(b[3], {0.00, 0.06, 0.2});  // P_bb4* = P_lnc - w2 V_ln
}

TEST_CASE("algorithms 6.3-6.4 measure d_g, d_bl,g, h_bb, w_bb1, w_bb2 and the sign on the scene") {
  const auto views = testing::observe(testing::scene_object());
  const TargetMeasurement m = measure_target_parameters(testing::sim_head(), views->view, scene_landmark_3d());
  REQUIRE(m.parameters);
  const TargetParameters& p = *m.parameters;
  CHECK(p.grasp.grasp_size_m == Approx(0.03).margin(1e-9));
  CHECK(p.grasp.landmark_distance_m == Approx(0.01).margin(1e-9));
  CHECK(p.box.h_m == Approx(0.05).margin(1e-9));
  CHECK(p.box.w1_m == Approx(0.02).margin(1e-9));
  CHECK(p.box.w2_m == Approx(0.03).margin(1e-9));
  // Grasp 1 -> 2 is +x of the object, the base is towards -y; at the target +x maps to -V_ln
  // = -X and -y to -V_lnn = +Y: a rotation by 180°, which side = +1 gives.
  CHECK(p.grasp.side == 1);
  CHECK(p.box.side == 1);
  CHECK(p.current_box.inclination_rad == Approx(30.0 * std::numbers::pi / 180.0).margin(1e-9));

  SECTION("max_turn_deg: the far side is the base when the near one turns the grasp too far") {
    // The near side turns the grasp by 180° - 30° = 150°, the far side by 30°.
    const TargetMeasurement at_140 = measure_target_parameters(testing::sim_head(), views->view, scene_landmark_3d(), 140.0);
    REQUIRE(at_140.parameters);
    CHECK(at_140.parameters->grasp.landmark_distance_m == Approx(0.04).margin(1e-9));  // h_bb - d_bl,g
    CHECK(at_140.parameters->grasp.side == -1);
    CHECK(at_140.parameters->box.h_m == Approx(0.05).margin(1e-9));
    const TargetMeasurement at_160 = measure_target_parameters(testing::sim_head(), views->view, scene_landmark_3d(), 160.0);
    REQUIRE(at_160.parameters);
    CHECK(at_160.parameters->grasp.landmark_distance_m == Approx(0.01).margin(1e-9));  // 150° is allowed
    CHECK(at_160.parameters->grasp.side == 1);
  }

  SECTION("grasp points the other way round swap w_bb1, w_bb2 and the sign") {
    testing::PlanarObject o = testing::scene_object();
    std::swap(o.g1, o.g2);
    const auto v = testing::observe(o);
    const TargetMeasurement s = measure_target_parameters(testing::sim_head(), v->view, scene_landmark_3d());
    REQUIRE(s.parameters);
    CHECK(s.parameters->grasp.side == -1);
    CHECK(s.parameters->box.w1_m == Approx(0.03).margin(1e-9));
    CHECK(s.parameters->box.w2_m == Approx(0.02).margin(1e-9));
  }
}

TEST_CASE("the target grasp and box are the current ones turned in their plane, never mirrored") {
  // For a rectangle aligned with its grasp, the target box must be the rectangle moved by the
  // rigid motion that takes the current grasp to the target grasp.
  const LandmarkSegment l = scene_landmark_3d();
  for (const double angle : {-170.0, -95.0, -30.0, 0.0, 45.0, 100.0, 160.0}) {
    for (const bool reversed : {false, true}) {
      testing::PlanarObject o = testing::scene_object();
      o.angle_deg = angle;
      if (reversed) std::swap(o.g1, o.g2);
      const auto v = testing::observe(o);
      const TargetMeasurement m = measure_target_parameters(testing::sim_head(), v->view, l);
      REQUIRE(m.parameters);
      const TargetGraspPoints g = target_grasp(l, m.parameters->grasp);
      const std::array<Eigen::Vector3d, 4> box = target_bounding_box(l, m.parameters->box);
      // The rigid motion in the plane: rotation taking (g2 - g1) to (g2* - g1*), g1 to g1*.
      const Eigen::Vector3d d = (o.in_left(o.g2) - o.in_left(o.g1)).normalized();
      const Eigen::Vector3d dt = (g.g2_m - g.g1_m).normalized();
      const double rot = std::atan2(cross_z(d, dt), d.dot(dt));
      auto moved = [&](const Eigen::Vector2d& p) {
        const Eigen::Vector3d q = o.in_left(p) - o.in_left(o.g1);
        return Eigen::Vector3d(g.g1_m.x() + std::cos(rot) * q.x() - std::sin(rot) * q.y(),
                               g.g1_m.y() + std::sin(rot) * q.x() + std::cos(rot) * q.y(), g.g1_m.z());
      };
      for (const Eigen::Vector2d& corner : o.outline) {
        const Eigen::Vector3d target = moved(corner);
        double nearest = 1e9;
        for (const Eigen::Vector3d& b : box) nearest = std::min(nearest, (b - target).norm());
        INFO("angle " << angle << (reversed ? " reversed" : "") << ": corner (" << corner.transpose() << ")");
        CHECK(nearest < 1e-9);
      }
    }
  }
}

TEST_CASE("degenerate views are refused with a reason") {
  const LandmarkSegment l = scene_landmark_3d();
  testing::PlanarObject o = testing::scene_object();
  o.g2 = o.g1;
  auto v = testing::observe(o);
  CHECK_THAT(measure_target_parameters(testing::sim_head(), v->view, l).error, Contains("coincide in 3D"));

  v = testing::observe(testing::scene_object());
  GraspView view = v->view;
  view.right_contour = {};
  CHECK_THAT(measure_target_parameters(testing::sim_head(), view, l).error, Contains("no object contour in the right image"));

  view = v->view;
  view.g1.left.u_px = std::nan("");
  CHECK_THAT(measure_target_parameters(testing::sim_head(), view, l).error, Contains("grasp point 1 cannot be reconstructed"));

  view = v->view;
  std::swap(view.g1.left, view.g1.right);
  CHECK_THAT(measure_target_parameters(testing::sim_head(), view, l).error, Contains("negative disparity"));

  // A flat object: every contour point on the grasp line.
  testing::PlanarObject flat = testing::rectangle(-0.02, 0.02, 0.0, 0.0);
  v = testing::observe(flat);
  CHECK_THAT(measure_target_parameters(testing::sim_head(), v->view, l).error, Contains("bounding box is flat"));
}
