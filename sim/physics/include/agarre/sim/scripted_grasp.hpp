// A scripted grasp without vision (issue 7's acceptance test of the physics): from ground-truth
// grasp points, move the tcp above the grasp, descend, close with a force limit, lift 10 cm,
// hold 2 s, carry sideways 10 cm, and measure whether the object stayed in the hand. Works with
// the arm and with the floating gripper: both are driven by tcp screws only.
#pragma once

#include <Eigen/Core>
#include <string>

#include "agarre/sim/physics_world.hpp"

namespace agarre::sim {

struct GraspTarget {
  int object = 0;
  // Two points on the object's outline, world frame (their z is ignored): the fingers close
  // along the line through them, centred on their midpoint.
  Eigen::Vector3d point_a_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_b_world = Eigen::Vector3d::Zero();
};

struct ScriptedGraspParams {
  double grip_force_n = 8.0;
  double opening_margin_m = 0.015;  // each side, beyond the grasp points
  double approach_height_m = 0.08;  // tcp above the object's top before the descent
  double fingertip_height_m = 0.004;  // tcp (fingertips) above the table when closing
  double lift_m = 0.10;
  double hold_s = 2.0;
  double carry_m = 0.10;           // sideways (world y, towards y = 0)
  double speed_m_s = 0.12;
  double max_slip_m = 0.004;       // more than this counts as not held
  double timeout_per_motion_s = 6.0;
};

struct ScriptedGraspOutcome {
  bool held = false;
  std::string reason;              // why not held (empty when held)
  double slip_mm = 0.0;            // object displacement in the tcp frame, closed -> end
  double rotation_slip_deg = 0.0;
  double max_penetration_mm = 0.0; // deepest finger/object contact seen
  double lift_height_m = 0.0;      // how far the object rose
  double closed_width_m = 0.0;
  double grip_force_n = 0.0;       // mean of the two fingers' inner-face forces at the end
  double time_closed_s = 0.0;      // world time when both fingers held the object
  double time_end_s = 0.0;
};

ScriptedGraspOutcome run_scripted_grasp(PhysicsWorld& world, const GraspTarget& target,
                                        const ScriptedGraspParams& params = {});

// Moves the tcp to `target` (world) with a proportional screw, stepping the world; true when
// reached within 0.5 mm and 0.3° before `timeout_s`. Used by the grasp script and the tests.
bool move_tcp_to(PhysicsWorld& world, const Eigen::Isometry3d& target, double speed_m_s, double timeout_s);

}  // namespace agarre::sim
