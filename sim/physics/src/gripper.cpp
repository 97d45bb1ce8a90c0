// The parallel-jaw gripper (thesis §1.2.1): two prismatic fingers, each with a force-limited
// velocity motor (impulse per step = force * dt, so the motor pushes with at most `force`), a
// gear constraint of ratio -1 that moves them together so the object ends up centred, and the
// joint limits of the opening.
#include <algorithm>
#include <cmath>

#include "world_impl.hpp"

namespace agarre::sim {
namespace {

constexpr double kWidthGain = 20.0;   // 1/s, opening error -> finger speed in width mode
constexpr double kCentreGain = 10.0;  // 1/s, keeps the two half openings equal against drift

}  // namespace

bool PhysicsWorld::Impl::setup_gripper(std::string* error) {
  RobotState& r = *robot;
  const RobotDescription& d = r.description;
  GripperControl& g = r.gripper;
  btMultiBody* mb = r.built.body.get();
  const double dt = settings.time_step_s;
  for (int f = 0; f < 2; ++f) {
    const int joint = d.joint_index(r.spec.finger_joints[f]);
    if (joint < 0 || d.joints[static_cast<std::size_t>(joint)].type != JointType::prismatic) {
      if (error) *error = d.source + " has no prismatic joint '" + r.spec.finger_joints[f] + "' (RobotSpec finger_joints)";
      return false;
    }
    const JointDescription& j = d.joints[static_cast<std::size_t>(joint)];
    g.link[static_cast<std::size_t>(f)] = r.built.joint_link[static_cast<std::size_t>(joint)];
    if (g.link[static_cast<std::size_t>(f)] < 0) {
      if (error) *error = d.source + ": finger joint '" + j.name + "' is not below the robot's root";
      return false;
    }
    g.lower = j.lower;
    g.upper = j.upper;
    g.speed = j.velocity_limit;
    g.effort = j.effort_limit;
    for (const CollisionShape& s : d.links[static_cast<std::size_t>(j.child_link)].collisions)
      if (s.kind == CollisionShape::Kind::box) g.finger_box_m = s.size_m;
  }
  const double half = std::clamp(r.spec.initial_opening_m / 2.0, g.lower, g.upper);
  g.target_half_m = half;
  for (int f = 0; f < 2; ++f) {
    const int link = g.link[static_cast<std::size_t>(f)];
    mb->setJointPos(link, half);
    auto motor = std::make_unique<btMultiBodyJointMotor>(mb, link, 0.0, g.force_n * dt);
    g.motor[static_cast<std::size_t>(f)] = motor.get();
    constraints.push_back(std::move(motor));
    constraints.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(mb, link, g.lower, g.upper));
  }
  // q_left = q_right: Bullet's gear row is q̇_a + ratio q̇_b = 0.
  auto gear = std::make_unique<btMultiBodyGearConstraint>(mb, g.link[0], mb, g.link[1], btVector3(0, 0, 0),
                                                          btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                          btMatrix3x3::getIdentity());
  gear->setGearRatio(-1.0);
  gear->setMaxAppliedImpulse(10.0 * g.effort * dt);
  constraints.push_back(std::move(gear));
  return true;
}

void PhysicsWorld::Impl::control_gripper() {
  GripperControl& g = robot->gripper;
  btMultiBody* mb = robot->built.body.get();
  const double q0 = mb->getJointPos(g.link[0]);
  const double q1 = mb->getJointPos(g.link[1]);
  const double mean = 0.5 * (q0 + q1);
  double v = 0.0;
  switch (g.mode) {
    case GripperMode::hold: v = 0.0; break;
    case GripperMode::close: v = -g.speed; break;
    case GripperMode::open:
    case GripperMode::width: v = std::clamp(kWidthGain * (g.target_half_m - mean), -g.speed, g.speed); break;
  }
  const double impulse = std::min(g.force_n, g.effort) * settings.time_step_s;
  g.motor[0]->setVelocityTarget(v - kCentreGain * (q0 - mean), 1.0);
  g.motor[1]->setVelocityTarget(v - kCentreGain * (q1 - mean), 1.0);
  g.motor[0]->setMaxAppliedImpulse(impulse);
  g.motor[1]->setMaxAppliedImpulse(impulse);
}

GripperState PhysicsWorld::Impl::gripper_state() const {
  GripperState s;
  if (!robot) return s;
  const GripperControl& g = robot->gripper;
  const btMultiBody* mb = robot->built.body.get();
  for (int f = 0; f < 2; ++f) {
    s.finger_position_m[static_cast<std::size_t>(f)] = mb->getJointPos(g.link[static_cast<std::size_t>(f)]);
    s.finger_velocity_m_s[static_cast<std::size_t>(f)] = mb->getJointVel(g.link[static_cast<std::size_t>(f)]);
  }
  s.width_m = s.finger_position_m[0] + s.finger_position_m[1];
  s.max_width_m = 2.0 * g.upper;
  sense_fingers(&s);
  return s;
}

void PhysicsWorld::open_gripper(double force_n) {
  if (!impl_->robot) return;
  GripperControl& g = impl_->robot->gripper;
  g.mode = GripperMode::open;
  g.target_half_m = g.upper;
  if (force_n > 0.0 && std::isfinite(force_n)) g.force_n = force_n;
}

void PhysicsWorld::close_gripper(double force_n) {
  if (!impl_->robot || !(force_n > 0.0) || !std::isfinite(force_n)) return;
  GripperControl& g = impl_->robot->gripper;
  g.mode = GripperMode::close;
  g.force_n = force_n;
}

void PhysicsWorld::move_gripper_to(double width_m, double force_n) {
  if (!impl_->robot || !std::isfinite(width_m) || !(force_n > 0.0) || !std::isfinite(force_n)) return;
  GripperControl& g = impl_->robot->gripper;
  g.mode = GripperMode::width;
  g.target_half_m = std::clamp(width_m / 2.0, g.lower, g.upper);
  g.force_n = force_n;
}

GripperState PhysicsWorld::gripper_state() const { return impl_->gripper_state(); }

}  // namespace agarre::sim
