// The screw command through the world's lock-step clock (sim_world.hpp): commands given in a
// cycle act over the time to the next cycle. The floating gripper follows a screw in its own
// frame exactly, so its displacement is the exponential of the constant twist; the arm follows
// it through resolved-rate control, within a small tracking error.
#include <catch2/catch.hpp>

#include <cmath>

#include "world_fixture.hpp"

namespace agarre::sim::test {
namespace {

std::string scene_xml(const std::string& mode) {
  return R"(<?xml version="1.0"?>
<scene version="1" name="screw test" seed="5">
  <physics time_step_s="0.004" solver_iterations="60"/>
  <robot mode=")" + mode + R"(" start_tcp_m="0.45 0 0.25" start_yaw_rad="0.4"/>
  <object file=")" + object_file("disk_40") + R"(" x_m="0.6" y_m="-0.2"/>
</scene>)";
}

// world_T_e after `duration_s` of the constant screw (v, w) in e from `start`: the screw's
// exponential, integrated finely (the body-frame twist is constant).
Eigen::Isometry3d expected_pose(const Eigen::Isometry3d& start, const EndEffectorScrew& screw, double duration_s) {
  constexpr int kSteps = 20000;
  const double dt = duration_s / kSteps;
  Eigen::Isometry3d pose = start;
  for (int k = 0; k < kSteps; ++k) {
    Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
    const double angle = screw.angular_rad_s.norm() * dt;
    if (angle > 0) delta.linear() = Eigen::AngleAxisd(angle, screw.angular_rad_s.normalized()).toRotationMatrix();
    // midpoint rule for the translation in the turning frame
    const Eigen::Matrix3d half =
        angle > 0 ? Eigen::AngleAxisd(angle / 2, screw.angular_rad_s.normalized()).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
    delta.translation() = half * screw.linear_m_s * dt;
    pose = pose * delta;
  }
  return pose;
}

// Runs `cycles` lock-step cycles of `period_s` commanding `screw` from cycle 0; returns the pose
// seen in the last cycle, i.e. after (cycles - 1) periods of motion.
Eigen::Isometry3d drive(SimWorld& world, const EndEffectorScrew& screw, int cycles, double period_s,
                        std::uint64_t first_cycle = 0, double start_s = 0.0) {
  for (int k = 0; k < cycles; ++k) {
    world.sync(first_cycle + static_cast<std::uint64_t>(k), start_s + k * period_s, period_s);
    world.command_screw(screw);
  }
  return world.tcp_pose();
}

double angle_between(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

}  // namespace

TEST_CASE("the floating gripper follows a commanded screw exactly", "[screw]") {
  auto world = build_world(scene_from_text(scene_xml("floating")), 5, /*render=*/false);
  const Eigen::Isometry3d start = world->tcp_pose();
  EndEffectorScrew screw;
  screw.linear_m_s = {0.03, -0.02, 0.04};
  screw.angular_rad_s = {0.0, 0.0, 0.5};

  SECTION("a 4-d.o.f. screw for 1 s") {
    screw.four_dof = true;
    const Eigen::Isometry3d end = drive(*world, screw, 26, 0.04);  // 25 periods of motion
    const Eigen::Isometry3d want = expected_pose(start, screw, 1.0);
    const double moved = (end.translation() - start.translation()).norm();
    const double error = (end.translation() - want.translation()).norm();
    INFO("moved " << moved << " m; position error " << error << " m, orientation error " << angle_between(end, want)
                  << " rad");
    CHECK(moved > 0.05);
    CHECK(error < 1e-4);  // 0.1 mm over 5.4 cm
    CHECK(angle_between(end, want) < 1e-4);
    CHECK(std::abs(angle_between(start, end) - 0.5) < 1e-4);
  }
  SECTION("a 6-d.o.f. screw for 0.8 s, then standing still") {
    screw.angular_rad_s = {0.2, -0.1, 0.3};
    const Eigen::Isometry3d end = drive(*world, screw, 21, 0.04);
    const Eigen::Isometry3d want = expected_pose(start, screw, 0.8);
    INFO("position error " << (end.translation() - want.translation()).norm() << " m, orientation error "
                           << angle_between(end, want) << " rad");
    CHECK((end.translation() - want.translation()).norm() < 1e-4);
    CHECK(angle_between(end, want) < 1e-4);
    const Eigen::Isometry3d still = drive(*world, EndEffectorScrew{}, 10, 0.04, 21, 0.84);
    // Cycle 21 still moved with the last screw over [0.8, 0.84]; afterwards nothing moves.
    const Eigen::Isometry3d after_last = expected_pose(start, screw, 0.84);
    CHECK((still.translation() - after_last.translation()).norm() < 1e-4);
    CHECK(world->tcp_velocity_in_e().norm() < 1e-9);
  }
}

TEST_CASE("the arm follows a commanded screw within a small tracking error", "[screw]") {
  auto world = build_world(scene_from_text(scene_xml("arm")), 5, /*render=*/false);
  world->advance(0.2);  // let the arm settle at its start pose
  const Eigen::Isometry3d start = world->tcp_pose();
  EndEffectorScrew screw;
  screw.linear_m_s = {0.04, 0.02, 0.05};
  screw.angular_rad_s = {0.0, 0.0, 0.3};
  screw.four_dof = true;
  const Eigen::Isometry3d end = drive(*world, screw, 26, 0.04, 0, 0.2);
  const Eigen::Isometry3d want = expected_pose(start, screw, 1.0);
  const double error = (end.translation() - want.translation()).norm();
  INFO("arm: position error " << error << " m over " << (want.translation() - start.translation()).norm()
                              << " m, orientation error " << angle_between(end, want) << " rad");
  CHECK(error < 5e-4);  // 0.5 mm over 6.7 cm (the motors take a few steps to accelerate)
  CHECK(angle_between(end, want) < 5e-3);
}

}  // namespace agarre::sim::test
