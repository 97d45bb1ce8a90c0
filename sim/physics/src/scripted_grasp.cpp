// See scripted_grasp.hpp. Every motion is a tcp screw in e recomputed at every physics step from
// the pose error, exactly what a visual servo would send, so arm and floating gripper behave alike.
#include "agarre/sim/scripted_grasp.hpp"

#include <algorithm>
#include <cmath>

namespace agarre::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPositionGain = 6.0;  // 1/s
constexpr double kRotationGain = 5.0;  // 1/s
constexpr double kMaxAngular = 1.0;    // rad/s

// The screw in e that moves the tcp towards `target`.
EndEffectorScrew screw_towards(const Eigen::Isometry3d& tcp, const Eigen::Isometry3d& target, double speed) {
  const Eigen::Matrix<double, 6, 1> e = pose_error(target, tcp);
  Eigen::Vector3d v = kPositionGain * e.head<3>();
  if (v.norm() > speed) v *= speed / v.norm();
  Eigen::Vector3d w = kRotationGain * e.tail<3>();
  if (w.norm() > kMaxAngular) w *= kMaxAngular / w.norm();
  EndEffectorScrew s;
  s.linear_m_s = tcp.linear().transpose() * v;
  s.angular_rad_s = tcp.linear().transpose() * w;
  return s;
}

struct Monitor {
  int object;
  double deepest_m = 0.0;
  int calls = 0;
  void sample(const PhysicsWorld& world) {
    if (calls++ % 4 != 0) return;  // every 4th step (1/60 s) is enough to see a penetration
    for (const ContactPoint& c : world.contacts()) {
      const bool finger_a = c.body_a.rfind("robot:finger", 0) == 0;
      const bool finger_b = c.body_b.rfind("robot:finger", 0) == 0;
      if ((finger_a && c.index_b == object) || (finger_b && c.index_a == object))
        deepest_m = std::min(deepest_m, c.distance_m);
    }
  }
};

// Holds the current screw at zero while stepping `duration_s`, sampling contacts.
void wait(PhysicsWorld& world, double duration_s, Monitor* monitor, const Eigen::Isometry3d* hold) {
  const double end = world.time_s() + duration_s;
  while (world.time_s() < end - 1e-9) {
    world.command_screw(hold ? screw_towards(world.tcp_pose(), *hold, 0.05) : EndEffectorScrew{});
    world.step_once();
    if (monitor) monitor->sample(world);
  }
}

}  // namespace

bool move_tcp_to(PhysicsWorld& world, const Eigen::Isometry3d& target, double speed_m_s, double timeout_s) {
  const double end = world.time_s() + timeout_s;
  while (world.time_s() < end) {
    const Eigen::Isometry3d tcp = world.tcp_pose();
    const Eigen::Matrix<double, 6, 1> e = pose_error(target, tcp);
    if (e.head<3>().norm() < 5e-4 && e.tail<3>().norm() < 0.3 * kPi / 180.0) {
      world.command_screw(EndEffectorScrew{});
      return true;
    }
    world.command_screw(screw_towards(tcp, target, speed_m_s));
    world.step_once();
  }
  world.command_screw(EndEffectorScrew{});
  return false;
}

ScriptedGraspOutcome run_scripted_grasp(PhysicsWorld& world, const GraspTarget& target,
                                        const ScriptedGraspParams& params) {
  ScriptedGraspOutcome out;
  const auto finish = [&](const std::string& reason) {
    out.reason = reason;
    out.time_end_s = world.time_s();
    world.command_screw(EndEffectorScrew{});
    return out;
  };
  if (!world.has_robot()) return finish("the world has no robot");
  if (target.object < 0 || target.object >= world.object_count()) return finish("no such object");
  Monitor monitor{target.object};

  // The grasp frame: tool down, X_e along the grasp line, the yaw of the two nearest the current one.
  const Eigen::Vector2d a = target.point_a_world.head<2>();
  const Eigen::Vector2d b = target.point_b_world.head<2>();
  const double distance = (b - a).norm();
  const Eigen::Vector2d mid = 0.5 * (a + b);
  const Eigen::Matrix3d r_now = world.tcp_pose().linear();
  const double yaw_now = std::atan2(r_now(1, 0), r_now(0, 0));
  double yaw = std::atan2(b.y() - a.y(), b.x() - a.x());
  while (yaw - yaw_now > kPi / 2) yaw -= kPi;
  while (yaw - yaw_now < -kPi / 2) yaw += kPi;
  const GripperState open_state = world.gripper_state();
  if (distance + 2 * params.opening_margin_m > open_state.max_width_m)
    return finish("the grasp (" + std::to_string(distance * 1000) + " mm) does not fit the gripper");

  const Eigen::Isometry3d object_start = world.object_pose(target.object);
  const double top = object_start.translation().z() + 0.05;  // a bound on the object's top (objects are thin)
  const Eigen::Isometry3d above =
      RobotSpec::tool_down(Eigen::Vector3d(mid.x(), mid.y(), std::max(top, 0.0) + params.approach_height_m), yaw);
  const Eigen::Isometry3d at_grasp =
      RobotSpec::tool_down(Eigen::Vector3d(mid.x(), mid.y(), params.fingertip_height_m), yaw);

  world.move_gripper_to(distance + 2 * params.opening_margin_m, 20.0);
  if (!move_tcp_to(world, above, params.speed_m_s, params.timeout_per_motion_s)) return finish("could not reach above the grasp");
  if (!move_tcp_to(world, at_grasp, 0.5 * params.speed_m_s, params.timeout_per_motion_s))
    return finish("could not descend to the grasp");

  // Close with the force limit until both inner faces touch the object and the fingers stop.
  world.close_gripper(params.grip_force_n);
  const double close_end = world.time_s() + 2.0;
  bool closed = false;
  while (world.time_s() < close_end && !closed) {
    world.command_screw(screw_towards(world.tcp_pose(), at_grasp, 0.05));
    world.step_once();
    monitor.sample(world);
    const GripperState g = world.gripper_state();
    closed = g.object_between == target.object && std::abs(g.finger_velocity_m_s[0]) < 1e-3 &&
             std::abs(g.finger_velocity_m_s[1]) < 1e-3;
  }
  if (!closed) return finish("the fingers did not close on the object from both sides");
  wait(world, 0.2, &monitor, &at_grasp);
  out.time_closed_s = world.time_s();
  const GripperState closed_state = world.gripper_state();
  out.closed_width_m = closed_state.width_m;
  const Eigen::Isometry3d tcp_T_object_closed = world.tcp_pose().inverse() * world.object_pose(target.object);

  Eigen::Isometry3d lifted = at_grasp;
  lifted.translation().z() += params.lift_m;
  if (!move_tcp_to(world, lifted, 0.5 * params.speed_m_s, params.timeout_per_motion_s)) return finish("could not lift");
  wait(world, params.hold_s, &monitor, &lifted);
  Eigen::Isometry3d carried = lifted;
  carried.translation().y() += carried.translation().y() > 0.0 ? -params.carry_m : params.carry_m;
  if (!move_tcp_to(world, carried, params.speed_m_s, params.timeout_per_motion_s)) return finish("could not carry");
  wait(world, 0.3, &monitor, &carried);

  const GripperState end_state = world.gripper_state();
  const Eigen::Isometry3d tcp_T_object_end = world.tcp_pose().inverse() * world.object_pose(target.object);
  out.slip_mm = 1000.0 * (tcp_T_object_end.translation() - tcp_T_object_closed.translation()).norm();
  out.rotation_slip_deg =
      Eigen::AngleAxisd(tcp_T_object_end.linear() * tcp_T_object_closed.linear().transpose()).angle() * 180.0 / kPi;
  out.lift_height_m = world.object_pose(target.object).translation().z() - object_start.translation().z();
  out.max_penetration_mm = -1000.0 * monitor.deepest_m;
  out.grip_force_n = 0.5 * (end_state.fingers[0].inner_face_force_n + end_state.fingers[1].inner_face_force_n);
  out.time_end_s = world.time_s();
  if (end_state.object_between != target.object) return finish("the object was lost (not between the fingers at the end)");
  if (out.lift_height_m < 0.5 * params.lift_m) return finish("the object did not rise with the gripper");
  if (out.slip_mm > 1000.0 * params.max_slip_m)
    return finish("the object slipped " + std::to_string(out.slip_mm) + " mm in the hand");
  out.held = true;
  out.reason.clear();
  return out;
}

}  // namespace agarre::sim
