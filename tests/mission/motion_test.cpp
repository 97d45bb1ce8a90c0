// Tests of the mission's motion library (plugins/mission/motion): tool motions by screws, the
// final-close grasp plan, the workspace guard (the final close's descent: final_close_test.cpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "agarre/mission/grasp_plan.hpp"
#include "agarre/mission/tcp_motion.hpp"
#include "agarre/mission/workspace_guard.hpp"

using namespace agarre::mission;

namespace {

// Integrates a screw in e over dt (the floating gripper's exact kinematics, first order).
Eigen::Isometry3d integrate(const Eigen::Isometry3d& pose, const Screw& s, double dt) {
  Eigen::Isometry3d next = pose;
  next.translation() += pose.linear() * s.head<3>() * dt;
  const Eigen::Vector3d w = s.tail<3>() * dt;
  if (w.norm() > 0) next.linear() = pose.linear() * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  return next;
}

}  // namespace

TEST_CASE("a pose vector round-trips and bad ones are refused") {
  const Eigen::Isometry3d p = tool_down({0.4, -0.1, 0.2}, 0.7);
  const Eigen::Quaterniond q(p.linear());
  const auto back = pose_from_vector({0.4, -0.1, 0.2, q.x(), q.y(), q.z(), q.w()});
  REQUIRE(back);
  CHECK((back->matrix() - p.matrix()).norm() < 1e-12);
  CHECK(tool_yaw(*back) == Approx(0.7));
  CHECK_FALSE(pose_from_vector({1, 2, 3}));
  CHECK_FALSE(pose_from_vector({0, 0, 0, 0, 0, 0, 0}));
  CHECK_FALSE(pose_from_vector({0, 0, NAN, 0, 0, 0, 1}));
}

TEST_CASE("the tool pointing down has Z_e along -Z and a right-handed frame") {
  const Eigen::Isometry3d p = tool_down({0, 0, 0.3}, 0.0);
  CHECK((p.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm() < 1e-15);
  CHECK((p.linear().col(1) - Eigen::Vector3d(0, -1, 0)).norm() < 1e-15);
  CHECK(p.linear().determinant() == Approx(1.0));
}

TEST_CASE("screw_towards brings the tool to the goal, turning included, within its speed limits") {
  Eigen::Isometry3d pose = tool_down({0.45, 0.0, 0.30}, 0.2);
  const Eigen::Isometry3d goal = tool_down({0.50, 0.05, 0.05}, 1.4);
  const MotionGains gains{2.0, 2.0, 0.05, 0.5};
  int steps = 0;
  for (; steps < 2000 && !reached(pose, goal, 0.0005, 0.002); ++steps) {
    const Screw s = screw_towards(pose, goal, gains);
    CHECK(s.head<3>().norm() <= 0.05 + 1e-12);
    CHECK(s.tail<3>().norm() <= 0.5 + 1e-12);
    pose = integrate(pose, s, 0.01);
  }
  CHECK(steps < 2000);
  CHECK(reached(pose, goal, 0.0005, 0.002));
  CHECK_FALSE(reached(tool_down({0.45, 0.0, 0.30}, 0.2), goal, 0.0005, 0.002));
}

TEST_CASE("the grasp plan centres the tool on the grasp, along the grasp line, above the table") {
  GraspPlanParams params;
  params.opening_margin_m = 0.005;
  params.lateral_error_m = 0.0;
  // A 40 mm grasp at 30 degrees, on a 10 mm thick object.
  const Eigen::Vector3d a(0.40, 0.00, 0.010), b = a + 0.04 * Eigen::Vector3d(std::cos(0.5236), std::sin(0.5236), 0.0);
  const GraspPlan plan = plan_grasp(a, b, 0.0, params);
  REQUIRE(plan.ok());
  CHECK(plan.grasp_width_m == Approx(0.04));
  CHECK(plan.opening_m == Approx(0.05));
  CHECK((plan.at_grasp.translation() - Eigen::Vector3d(0.5 * (a + b).x(), 0.5 * (a + b).y(), 0.0025)).norm() < 1e-12);
  CHECK(plan.above.translation().z() == Approx(0.040));
  CHECK(tool_yaw(plan.at_grasp) == Approx(0.5236).margin(1e-9));
  // X_e (the closing direction) along the grasp line.
  CHECK(std::abs(plan.at_grasp.linear().col(0).dot((b - a).normalized())) == Approx(1.0));
}

TEST_CASE("the grasp plan turns the least of the two opposite yaws") {
  const Eigen::Vector3d a(0.4, 0.0, 0.003), b(0.36, 0.0, 0.003);  // the line points along -X
  const GraspPlan plan = plan_grasp(a, b, 0.1, {});
  REQUIRE(plan.ok());
  CHECK(tool_yaw(plan.at_grasp) == Approx(0.0).margin(1e-12));
  const GraspPlan turned = plan_grasp(a, b, 2.0, {});
  // A 3 mm object: the fingertips at their height above the table, whatever the estimated top.
  CHECK(plan.at_grasp.translation().z() == Approx(0.0025));
  const GraspPlan below = plan_grasp({0.4, 0, -0.003}, {0.44, 0, -0.002}, 0.0, {});
  REQUIRE(below.ok());  // a thin object whose top the stereo puts 2.5 mm under the table
  CHECK(below.at_grasp.translation().z() == Approx(0.0025));
  CHECK(below.above.translation().z() > 0.03);
  CHECK(std::abs(tool_yaw(turned.at_grasp)) == Approx(std::numbers::pi));
}

TEST_CASE("the grasp plan opens for the lateral error beyond the margins, up to the gripper's largest opening") {
  // Issue 24: a 20 mm grasp was opened to 28 mm (4 mm each side) and a finger landed on the object.
  const Eigen::Vector3d a(0.44, 0.0, 0.015), b(0.46, 0.0, 0.015);
  GraspPlanParams params;  // margin 4 mm, lateral error 3 mm by default
  CHECK(params.lateral_error_m == Approx(0.003));
  CHECK(plan_grasp(a, b, 0.0, params).opening_m == Approx(0.034));
  // Near the gripper's limit the lateral error is given up first, not the grasp.
  const GraspPlan wide = plan_grasp({0.40, 0, 0.01}, {0.488, 0, 0.01}, 0.0, params);
  REQUIRE(wide.ok());
  CHECK(wide.opening_m == Approx(0.10));
  CHECK_FALSE(plan_grasp({0.40, 0, 0.01}, {0.493, 0, 0.01}, 0.0, params).ok());  // 93 + 2 x 4 mm > 100 mm
}

TEST_CASE("the grasp plan refuses what the gripper cannot do, saying why") {
  const Eigen::Vector3d a(0.4, 0.0, 0.003);
  CHECK_THAT(plan_grasp(a, a + Eigen::Vector3d(0.099, 0, 0), 0.0, {}).error, Catch::Contains("more than the gripper"));
  CHECK_THAT(plan_grasp(a, a, 0.0, {}).error, Catch::Contains("coincide"));
  CHECK_THAT(plan_grasp({0.4, 0, -0.03}, {0.44, 0, -0.03}, 0.0, {}).error, Catch::Contains("below the table"));
  CHECK_THAT(plan_grasp({0.4, 0, NAN}, {0.44, 0, 0.01}, 0.0, {}).error, Catch::Contains("not finite"));
}

TEST_CASE("the workspace guard removes only the motion that leaves the box or pushes into the table") {
  const Workspace box;
  Screw s;
  s << 0.01, 0.02, 0.03, 0.0, 0.0, 0.2;  // in e; the tool points down, yaw 0: world (vx, -vy, -vz)
  const Eigen::Isometry3d inside = tool_down({0.5, 0.0, 0.2}, 0.0);
  GuardResult g = guard_workspace(s, inside, box, false);
  CHECK_FALSE(g.clipped);
  CHECK((g.command - s).norm() < 1e-15);
  // Below the box: moving down (e +z) is removed, the rest kept.
  g = guard_workspace(s, tool_down({0.5, 0.0, 0.001}, 0.0), box, false);
  CHECK(g.outside);
  CHECK(g.clipped);
  CHECK(g.command(2) == Approx(0.0).margin(1e-15));
  CHECK(g.command(0) == Approx(0.01));
  CHECK(g.command(5) == Approx(0.2));
  CHECK_THAT(g.reason, Catch::Contains("tcp z"));
  // Moving back up from below is allowed.
  Screw up = s;
  up(2) = -0.03;
  CHECK_FALSE(guard_workspace(up, tool_down({0.5, 0.0, 0.001}, 0.0), box, false).clipped);
  // With the period: inside, the motion that would cross the face within one period is slowed to
  // end on it; a millimetre's lag outside is within the tolerance, not outside.
  Workspace tolerant = box;
  tolerant.outside_tolerance_m = 0.001;
  g = guard_workspace(s, tool_down({0.5, 0.0, 0.0025}, 0.0), tolerant, false, 0.04);
  CHECK_FALSE(g.outside);
  CHECK(g.clipped);
  CHECK(g.command(2) == Approx((0.0025 - 0.002) / 0.04));  // e +z is world -z
  CHECK_THAT(g.reason, Catch::Contains("nearing"));
  CHECK_FALSE(guard_workspace(s, tool_down({0.5, 0.0, 0.0015}, 0.0), tolerant, false, 0.04).outside);
  CHECK(guard_workspace(s, tool_down({0.5, 0.0, 0.0005}, 0.0), tolerant, false, 0.04).outside);
  CHECK_FALSE(guard_workspace(s, inside, tolerant, false, 0.04).clipped);
  // Table contact inside the box: no downward motion.
  g = guard_workspace(s, inside, box, true);
  CHECK(g.command(2) == Approx(0.0).margin(1e-15));
  CHECK_THAT(g.reason, Catch::Contains("table"));
}

TEST_CASE("the workspace guard stops pushing down while a finger presses harder than the bound") {
  // Issue 24: a finger landed on the object and the arm went on pushing down at 280 N.
  Workspace box;
  box.max_finger_force_n = 30.0;
  Screw down;
  down << 0.002, 0.0, 0.01, 0.0, 0.0, 0.1;  // e +z is world -z (the tool points down)
  const Eigen::Isometry3d pose = tool_down({0.45, 0.0, 0.015}, 0.0);
  GuardResult g = guard_workspace(down, pose, box, false, 0.0, 280.0);
  CHECK(g.clipped);
  CHECK(g.command(2) == Approx(0.0).margin(1e-15));
  CHECK(g.command(0) == Approx(0.002));  // sideways and turning are kept
  CHECK(g.command(5) == Approx(0.1));
  CHECK_THAT(g.reason, Catch::Contains("a finger presses 280") && Catch::Contains("more than 30"));
  Screw up = down;
  up(2) = -0.01;
  CHECK_FALSE(guard_workspace(up, pose, box, false, 0.0, 280.0).clipped);  // backing off is allowed
  CHECK_FALSE(guard_workspace(down, pose, box, false, 0.0, 30.0).clipped);
  box.max_finger_force_n = 0.0;  // no bound
  CHECK_FALSE(guard_workspace(down, pose, box, false, 0.0, 280.0).clipped);
}
