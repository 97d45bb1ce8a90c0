// The control law (thesis §6.5.3): the sign of the command, the smoothing of eq. 6.33, the
// statuses and their reasons, the limits, the adaptive gain, the observability report and the
// parameter validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "agarre/control/control_law.hpp"
#include "agarre/control/interaction_matrix.hpp"
#include "control_scene.hpp"
#include "kinematic_plant.hpp"

using namespace agarre;
using namespace agarre::control;
using Catch::Matchers::Contains;

namespace {

const vision::StereoCalibration& calib() {
  static const vision::StereoCalibration c = testing::sim_calibration();
  return c;
}

testing::KinematicPlant plant_at(const vision::RigidTransform& pose) {
  return testing::KinematicPlant(calib(), testing::grasp_scene_points(calib()), pose);
}

double feature_error(const ServoFeatures& f, const ServoTarget& t) {
  FeatureVector s;
  normalised_features(calib().head, f, s);
  ServoFeatures target_pixels;
  target_pixels.point_count = t.point_count;
  for (int i = 0; i < t.point_count; ++i) target_pixels.points[static_cast<std::size_t>(i)] = t.points[static_cast<std::size_t>(i)].pixels;
  FeatureVector s_star;
  normalised_features(calib().head, target_pixels, s_star);
  return (s - s_star).norm();
}

ControlLawParams plain(DofMode dof) {
  ControlLawParams p;
  p.dof = dof;
  p.gain = 1.0;
  p.smooth_features = false;
  return p;
}

}  // namespace

TEST_CASE("the command reduces the error, the thesis's ṙ applied literally increases it") {
  const DofMode dof = GENERATE(DofMode::four, DofMode::six);
  const testing::KinematicPlant start = plant_at(testing::pose_offset(0.02, -0.01, 0.03, 0, 0, 12));
  const ServoTarget target = testing::scene_target(calib(), calib(), 2);
  ControlLaw law(calib(), plain(dof));
  const ServoFeatures f = start.observe(2);
  const ControlOutput& out = law.step(f, target);
  REQUIRE(out.status == ServoStatus::running);
  const double before = feature_error(f, target);
  testing::KinematicPlant forward = start;
  forward.apply(out.command, 0.01);
  testing::KinematicPlant literal = start;
  literal.apply(-out.command, 0.01);  // ṙ = -λ L^† e of eq. 6.34 sent as is
  CHECK(feature_error(forward.observe(2), target) < 0.995 * before);
  CHECK(feature_error(literal.observe(2), target) > before);
}

TEST_CASE("the command is λ L^† (s - s*) with L at the target, with smoothing, of (s(t) + s(t-1)) / 2") {
  const ServoTarget target = testing::scene_target(calib(), calib(), 2);
  const ServoFeatures f0 = plant_at(testing::pose_offset(0.02, 0, 0, 0, 0, 5)).observe(2);
  const ServoFeatures f1 = plant_at(testing::pose_offset(0.015, 0.005, 0.01, 0, 0, 3)).observe(2);
  ControlLawParams p = plain(DofMode::four);
  p.gain = 0.7;
  p.smooth_features = true;
  ControlLaw law(calib(), p);
  law.step(f0, target);
  const Twist second = law.step(f1, target).command;

  // By hand: L (eqs. 6.23-6.28) at the target, its pseudo-inverse, the averaged features.
  std::array<PointAtDepth, 2> left{};
  std::array<PointAtDepth, 2> right{};
  for (std::size_t i = 0; i < 2; ++i) {
    const Eigen::Vector2d xl = calib().head.left.normalised(target.points[i].pixels.left);
    const Eigen::Vector2d xr = calib().head.right.normalised(target.points[i].pixels.right);
    left[i] = {xl.x(), xl.y(), target.points[i].left_depth_m};
    right[i] = {xr.x(), xr.y(), target.points[i].right_depth_m};
  }
  StackedMatrix<4> l;
  stereo_interaction_matrix(left.data(), right.data(), 2, *calib().left_configuration, *calib().right_configuration, l);
  const Eigen::Matrix<double, 8, 4> l8 = l;
  const Eigen::Matrix<double, 4, 8> l_pinv = (l8.transpose() * l8).inverse() * l8.transpose();
  FeatureVector s0, s1, s_star;
  normalised_features(calib().head, f0, s0);
  normalised_features(calib().head, f1, s1);
  ServoFeatures t = ServoFeatures::grasp(target.points[0].pixels, target.points[1].pixels);
  normalised_features(calib().head, t, s_star);
  const Eigen::Vector4d v4 = 0.7 * l_pinv * (0.5 * (s1 + s0) - s_star);
  Twist expected;
  expected << v4(0), v4(1), v4(2), 0.0, 0.0, v4(3);
  CHECK((second - expected).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("an infeasible, a mismatched or a behind-the-camera target stops the arm with a reason") {
  const ServoFeatures f = plant_at(testing::pose_offset(0.01, 0, 0, 0, 0, 0)).observe(2);
  ControlLaw law(calib(), plain(DofMode::four));
  ServoTarget target = testing::scene_target(calib(), calib(), 2);
  REQUIRE(law.step(f, target).status == ServoStatus::running);

  ServoTarget infeasible = target;
  infeasible.feasible = false;
  const ControlOutput& a = law.step(f, infeasible);
  CHECK(a.status == ServoStatus::infeasible_target);
  CHECK(a.command.isZero());
  CHECK_THAT(a.reason, Contains("infeasible"));

  ServoTarget four = testing::scene_target(calib(), calib(), 4);
  const ControlOutput& b = law.step(f, four);
  CHECK(b.status == ServoStatus::invalid_target);
  CHECK_THAT(b.reason, Contains("4 points and the features 2"));

  ServoTarget behind = target;
  behind.points[1].right_depth_m = -0.2;
  const ControlOutput& c = law.step(f, behind);
  CHECK(c.status == ServoStatus::invalid_target);
  CHECK_THAT(c.reason, Contains("target point 2"));
  CHECK(c.command.isZero());
}

TEST_CASE("a feature that is NaN or off its image is reported lost, and the command is zero") {
  const ServoTarget target = testing::scene_target(calib(), calib(), 2);
  ControlLaw law(calib(), plain(DofMode::six));
  ServoFeatures f = plant_at(vision::RigidTransform()).observe(2);
  f.points[0].left.u_px = std::numeric_limits<double>::quiet_NaN();
  const ControlOutput& a = law.step(f, target);
  CHECK(a.status == ServoStatus::features_lost);
  CHECK_THAT(a.reason, Contains("grasp point 1 is not finite in the left image"));
  CHECK(a.command.isZero());

  f = plant_at(vision::RigidTransform()).observe(2);
  f.points[1].right.v_px = 480.0;
  CHECK_THAT(law.step(f, target).reason, Contains("grasp point 2 is off the image in the right image"));

  // Behind the camera: the plant gives NaN, as a tracker would lose the point.
  const ServoFeatures behind = plant_at(testing::pose_offset(0, 0, 0.4, 0, 0, 0)).observe(2);
  CHECK(law.step(behind, target).status == ServoStatus::features_lost);
}

TEST_CASE("converged after the configured cycles below the threshold, diverging after cycles of growth") {
  ControlLawParams p = plain(DofMode::four);
  p.convergence.converged_cycles = 3;
  p.convergence.diverging_cycles = 4;
  ControlLaw law(calib(), p);
  const ServoTarget target = testing::scene_target(calib(), calib(), 2);
  const ServoFeatures at_goal = plant_at(vision::RigidTransform()).observe(2);
  CHECK(law.step(at_goal, target).status == ServoStatus::running);
  CHECK(law.step(at_goal, target).status == ServoStatus::running);
  CHECK(law.step(at_goal, target).status == ServoStatus::converged);
  CHECK(law.output().max_error_px < 1e-9);

  law.reset();
  ServoStatus last = ServoStatus::running;
  int cycles = 0;
  for (double dx = 0.002; last == ServoStatus::running && cycles < 20; dx *= 1.5, ++cycles) {
    last = law.step(plant_at(testing::pose_offset(dx, 0, 0, 0, 0, 0)).observe(2), target).status;
  }
  CHECK(last == ServoStatus::diverging);
  CHECK(cycles == 5);  // the first step has no previous error, then 4 cycles of growth
  CHECK_THAT(law.output().reason, Contains("grown for 4 cycles"));
  CHECK_FALSE(law.output().command.isZero());  // a signal: the command is still given
}

TEST_CASE("settled: an error that stops decreasing above the threshold converges once below settled_error_px") {
  ControlLawParams p = plain(DofMode::four);
  p.convergence.converged_error_px = 0.5;
  p.convergence.settled_cycles = 6;
  p.convergence.settled_improvement_px = 0.5;
  const ServoTarget target = testing::scene_target(calib(), calib(), 2);
  // A pose the law is not allowed to leave: the error floor of an unreachable target.
  const ServoFeatures stuck = plant_at(testing::pose_offset(0.002, 0, 0, 0, 0, 0)).observe(2);

  ControlLaw off(calib(), p);  // settled_error_px = 0: never converged on a floor
  for (int i = 0; i < 20; ++i) CHECK(off.step(stuck, target).status == ServoStatus::running);
  const double floor_px = off.output().max_error_px;
  REQUIRE(floor_px > 1.0);

  p.convergence.settled_error_px = floor_px + 1.0;
  ControlLaw on(calib(), p);
  int cycles = 0;
  while (on.step(stuck, target).status == ServoStatus::running && cycles < 20) ++cycles;
  CHECK(on.output().status == ServoStatus::converged);
  CHECK(cycles == 6);  // the first cycle sets the best error, then 6 without improvement
  CHECK_THAT(on.output().reason, Contains("settled"));

  // Above settled_error_px a floor is no convergence.
  p.convergence.settled_error_px = floor_px - 0.5;
  ControlLaw above(calib(), p);
  for (int i = 0; i < 20; ++i) CHECK(above.step(stuck, target).status == ServoStatus::running);
}

TEST_CASE("speed and acceleration limits scale the screw without turning it") {
  const ServoTarget target = testing::scene_target(calib(), calib(), 2);
  const ServoFeatures far = plant_at(testing::pose_offset(0.02, -0.015, 0.02, 0, 0, 15)).observe(2);
  ControlLaw free_law(calib(), plain(DofMode::four));
  const Twist unlimited = free_law.step(far, target).command;

  ControlLawParams p = plain(DofMode::four);
  p.limits.max_linear_speed_m_s = 0.25 * unlimited.head<3>().norm();
  ControlLaw speed_law(calib(), p);
  const ControlOutput& s = speed_law.step(far, target);
  CHECK(s.speed_limited);
  CHECK(s.command.head<3>().norm() == Approx(p.limits.max_linear_speed_m_s));
  CHECK(s.command.normalized().dot(unlimited.normalized()) == Approx(1.0));

  p = plain(DofMode::four);
  p.limits.max_linear_acceleration_m_s2 = 0.05;
  p.period_s = 0.04;
  ControlLaw accel_law(calib(), p);
  const ControlOutput& a = accel_law.step(far, target);  // from rest
  CHECK(a.acceleration_limited);
  CHECK(a.command.head<3>().norm() == Approx(0.05 * 0.04));
  const Twist first = a.command;
  const Twist second = accel_law.step(far, target).command;
  CHECK((second - first).head<3>().norm() <= 0.05 * 0.04 * (1 + 1e-12));
}

TEST_CASE("the adaptive gain λ(x) = a exp(-b x) + c") {
  const AdaptiveGain g{4.0, 0.4, 30.0};
  CHECK(g.at(0.0) == Approx(4.0));
  CHECK(g.at(10.0) == Approx(0.4).margin(1e-12));
  CHECK((g.at(1e-7) - g.at(0.0)) / 1e-7 == Approx(-30.0).epsilon(1e-4));  // slope λ'(0) (decreasing)
  CHECK(AdaptiveGain{0.5, 0.5, 0.0}.at(3.0) == 0.5);                    // constant

  ControlLawParams p = plain(DofMode::four);
  p.adaptive_gain = g;
  ControlLaw law(calib(), p);
  const ControlOutput& out =
      law.step(plant_at(testing::pose_offset(0.01, 0, 0, 0, 0, 0)).observe(2), testing::scene_target(calib(), calib(), 2));
  CHECK(out.gain == Approx(g.at(out.task_inf_norm)));
  CHECK(out.gain < 4.0);
  CHECK(out.gain > 0.4);
}

TEST_CASE("with the two grasp points in six d.o.f. the rotation about the grasp line is reported unobservable") {
  ControlLaw law(calib(), plain(DofMode::six));
  const ServoFeatures f = plant_at(testing::pose_offset(0.01, 0, 0, 0, 0, 0)).observe(2);
  const ServoTarget target = testing::scene_target(calib(), calib(), 2);
  const ControlOutput& out = law.step(f, target);
  REQUIRE(out.status == ServoStatus::running);
  CHECK(out.rank == 5);
  REQUIRE(out.unobservable_count == 1);
  // The grasp line at the target, in the end-effector frame (world = end effector at the goal).
  const std::vector<Eigen::Vector3d> points = testing::grasp_scene_points(calib());
  const Eigen::Vector3d axis = (points[1] - points[0]).normalized();
  const Twist n = out.unobservable.col(0);
  const Eigen::Vector3d w = n.tail<3>();
  REQUIRE(w.norm() > 0.1);
  CHECK(std::abs(w.normalized().dot(axis)) == Approx(1.0).margin(1e-9));
  // A rotation about a line through P: V = P x ω, for both grasp points.
  CHECK((n.head<3>() - points[0].cross(w)).norm() < 1e-9);
  CHECK((n.head<3>() - points[1].cross(w)).norm() < 1e-9);
  // The command never turns about that line.
  CHECK(std::abs(out.command.dot(n)) < 1e-12);

  SECTION("extra points on the object make all six observable") {
    ControlLaw six(calib(), plain(DofMode::six));
    const ControlOutput& o = six.step(plant_at(testing::pose_offset(0.01, 0, 0, 0, 0, 0)).observe(4),
                                      testing::scene_target(calib(), calib(), 4));
    CHECK(o.rank == 6);
    CHECK(o.unobservable_count == 0);
  }
  SECTION("the four d.o.f. are observable with the grasp points alone") {
    ControlLaw four(calib(), plain(DofMode::four));
    const ControlOutput& o = four.step(f, target);
    CHECK(o.rank == 4);
    CHECK(o.unobservable_count == 0);
    CHECK(o.condition_number < 100.0);
  }
}

TEST_CASE("parameters are validated with sentences naming the field") {
  ControlLawParams p;
  CHECK(validation_error(p).empty());
  p.gain = -1;
  CHECK(validation_error(p) == "gain must be positive and finite, got -1");
  p = {};
  p.singular_value_threshold = 0;
  CHECK_THAT(validation_error(p), Contains("singular_value_threshold must be in (0, 1)"));
  p = {};
  p.period_s = std::numeric_limits<double>::quiet_NaN();
  CHECK_THAT(validation_error(p), Contains("period_s must be positive"));
  p = {};
  p.limits.max_angular_speed_rad_s = -2;
  CHECK_THAT(validation_error(p), Contains("max_angular_speed_rad_s must be finite and >= 0"));
  p = {};
  p.adaptive_gain = AdaptiveGain{0.1, 0.4, 30};
  CHECK_THAT(validation_error(p), Contains("gain_at_zero must be finite and at least gain_at_infinity"));
  p = {};
  p.convergence.converged_cycles = 0;
  CHECK_THAT(validation_error(p), Contains("converged_cycles must be at least 1"));

  p = {};
  p.gain = 0;
  CHECK_THROWS_WITH(ControlLaw(calib(), p), Contains("control law: gain must be positive"));
  vision::StereoCalibration no_mount = calib();
  no_mount.right_configuration.reset();
  CHECK_THROWS_WITH(ControlLaw(no_mount, ControlLawParams{}), Contains("no camera configuration"));
}

TEST_CASE("servo targets reconstruct their depths, bad pixels are refused") {
  const ServoTarget t = testing::scene_target(calib(), calib(), 2);
  const testing::KinematicPlant goal = plant_at(vision::RigidTransform());
  CHECK(t.points[0].left_depth_m == Approx(goal.in_camera(0, vision::CameraSide::left).z()).epsilon(1e-9));
  CHECK(t.points[1].right_depth_m == Approx(goal.in_camera(1, vision::CameraSide::right).z()).epsilon(1e-9));
  StereoPixel swapped[2] = {{t.points[0].pixels.right, t.points[0].pixels.left}, t.points[1].pixels};
  const ServoTargetResult r = make_servo_target(calib().head, swapped, 2);
  CHECK_FALSE(r.target);
  CHECK_THAT(r.error, Contains("target point 1 cannot be reconstructed: negative disparity"));
  CHECK_THAT(make_servo_target(calib().head, swapped, 1).error, Contains("2 to 8 points"));
}

TEST_CASE("feature points: two grasp points, then up to six extra ones") {
  const StereoPixel p{{100, 200}, {80, 200}};
  ServoFeatures f = ServoFeatures::grasp(p, p);
  for (int i = 0; i < kMaxExtraPoints; ++i) CHECK(f.add_extra(p));
  CHECK(f.point_count == kMaxFeaturePoints);
  CHECK_FALSE(f.add_extra(p));
  CHECK(f.point_count == kMaxFeaturePoints);
  ServoFeatures none;
  none.point_count = 0;
  CHECK_THAT(lost_feature_reason(calib().head, none), Contains("the features have 0 points"));
}
