// The scripted grasp (no vision): descend, close, lift 10 cm, hold 2 s, carry 10 cm sideways,
// on a box, a disk and an L shape, with the arm and with the floating gripper.
#include <catch2/catch.hpp>

#include "physics_fixture.hpp"

using namespace agarre::sim;

namespace {

void check_held(RobotMode mode, const RigidObjectSpec& spec, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  auto world = test::make_world(mode);
  GraspTarget target;
  target.object = test::add_settled(*world, spec);
  target.point_a_world = a;
  target.point_b_world = b;
  const ScriptedGraspOutcome out = run_scripted_grasp(*world, target);
  INFO(spec.name << (mode == RobotMode::arm ? " with the arm" : " floating") << ": " << out.reason << "; slip "
                 << out.slip_mm << " mm, " << out.rotation_slip_deg << " deg, penetration " << out.max_penetration_mm
                 << " mm, lift " << out.lift_height_m << " m, width " << out.closed_width_m << " m, force "
                 << out.grip_force_n << " N, closed at " << out.time_closed_s << " s, end " << out.time_end_s << " s");
  CHECK(out.held);
  CHECK(out.slip_mm < 3.0);
  CHECK(out.max_penetration_mm < 1.5);
  CHECK(out.lift_height_m > 0.09);
}

}  // namespace

TEST_CASE("scripted grasps hold a box, a disk and an L shape", "[grasp]") {
  const auto mode = GENERATE(RobotMode::arm, RobotMode::floating_gripper);
  SECTION("box, yawed 30°") {
    const double c = std::cos(0.5236), s = std::sin(0.5236);
    const Eigen::Vector3d centre(0.5, 0.1, 0.0), axis(c, s, 0.0);
    check_held(mode, test::box_object(0.05, 0.03, 0.02, 0.5, 0.1, 0.5236), centre - 0.025 * axis, centre + 0.025 * axis);
  }
  SECTION("disk") {
    check_held(mode, test::disk_object(0.025, 0.012, 0.45, -0.1), Eigen::Vector3d(0.45, -0.125, 0),
               Eigen::Vector3d(0.45, -0.075, 0));
  }
  SECTION("L shape across its long arm") {
    // The long arm spans y in [-0.01, 0.01] around the object origin; grasp it across at x = 0.01.
    check_held(mode, test::l_object(0.55, 0.0), Eigen::Vector3d(0.56, -0.01, 0), Eigen::Vector3d(0.56, 0.01, 0));
  }
}
