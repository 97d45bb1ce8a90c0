// The robot in the world (thesis §6.6): the arm as a fixed-base btMultiBody whose joints are
// velocity motors fed by the resolved-rate controller at every physics step, or the gripper
// alone on a floating base that follows the commanded screw exactly (kinematic), so that its
// fingers still push, squeeze and lift objects through real contacts.
#include <cmath>

#include "world_impl.hpp"

namespace agarre::sim {
namespace {

// The tool-down home of sim/robots/agarre_arm.urdf (upper arm up, forearm forward, wrist down):
// the seed of the inverse kinematics for the initial tcp pose.
const double kArmHome[6] = {0.0, -1.2, 1.9, 0.8707963267948966, 0.0, 0.0};

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

EndEffectorScrew sanitised(const EndEffectorScrew& s) {
  EndEffectorScrew out = s;
  if (!out.linear_m_s.allFinite()) out.linear_m_s.setZero();
  if (!out.angular_rad_s.allFinite()) out.angular_rad_s.setZero();
  return out;
}

}  // namespace

Eigen::Isometry3d PhysicsWorld::Impl::body_pose(int body) const {
  const btMultiBody* mb = robot->built.body.get();
  if (body < 0) return to_eigen(mb->getBaseWorldTransform());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const btMatrix3x3 r = mb->localFrameToWorld(body, btMatrix3x3::getIdentity());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = r[i][j];
  t.translation() = to_eigen(mb->localPosToWorld(body, btVector3(0, 0, 0)));
  return t;
}

bool PhysicsWorld::Impl::load_robot(const RobotSpec& spec, std::string* error) {
  if (robot) {
    if (error) *error = "a robot is already loaded in this world";
    return false;
  }
  auto r = std::make_unique<RobotState>();
  r->spec = spec;
  std::optional<RobotDescription> description = load_robot_description(spec.urdf_path, error);
  if (!description) return false;
  r->description = std::move(*description);
  const RobotDescription& d = r->description;
  for (const std::string* name : {&spec.base_link, &spec.tcp_link, &spec.gripper_root_link}) {
    if (d.link_index(*name) < 0) {
      if (error) *error = d.source + " has no link '" + *name + "' (RobotSpec)";
      return false;
    }
  }
  const int tcp = d.link_index(spec.tcp_link);
  const bool arm = spec.mode == RobotMode::arm;
  const double dt = settings.time_step_s;
  MultiBodyOptions options;
  options.margin_m = settings.collision_margin_m;
  options.friction = settings.finger_friction;
  options.spinning_friction = settings.finger_spinning_friction;
  options.friction_anchors = settings.friction_anchors;

  Eigen::VectorXd q;
  if (arm) {
    r->kinematics = ArmKinematics::create(d, spec.base_link, spec.tcp_link, error);
    if (!r->kinematics) return false;
    const int n = r->kinematics->joint_count();
    q = Eigen::VectorXd::Zero(n);
    if (spec.home_joint_positions.size() == n) q = spec.home_joint_positions;
    else if (n == 6) q = Eigen::Map<const Eigen::VectorXd>(kArmHome, 6);
    // Seeds: the home, then the home turned towards the target about the first joint (the
    // numerical inverse is local; the pan angle is the one it cannot find from far away).
    const Eigen::Isometry3d base_T_tcp = spec.base_pose.inverse() * spec.initial_tcp_pose;
    const double towards = std::atan2(base_T_tcp.translation().y(), base_T_tcp.translation().x());
    bool reached = false;
    const Eigen::VectorXd home = q;
    for (const double pan : {0.0, towards, towards - 0.3, towards + 0.3}) {
      q = home;
      q(0) += pan;
      if ((reached = r->kinematics->inverse(base_T_tcp, &q))) break;
    }
    if (!reached) {
      const Eigen::Vector3d p = spec.initial_tcp_pose.translation();
      if (error)
        *error = "RobotSpec initial_tcp_pose (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                 std::to_string(p.z()) + ") m is out of reach of " + d.source;
      return false;
    }
    if (!build_multibody(d, d.link_index(spec.base_link), true, spec.base_pose, options, world.get(), &r->built, error))
      return false;
  } else {
    const int root = d.link_index(spec.gripper_root_link);
    if (d.joint_path(spec.gripper_root_link, spec.tcp_link, error).empty() && root != tcp) return false;
    const Eigen::Isometry3d world_T_root = spec.initial_tcp_pose * d.zero_pose(root, tcp).inverse();
    if (!build_multibody(d, root, false, world_T_root, options, world.get(), &r->built, error)) return false;
    r->floating_tcp = spec.initial_tcp_pose;
  }
  btMultiBody* mb = r->built.body.get();
  mb->setCanSleep(false);
  r->tcp_body = r->built.link_body[static_cast<std::size_t>(tcp)];
  r->body_T_tcp = r->built.body_T_link[static_cast<std::size_t>(tcp)];

  if (arm) {
    const std::vector<std::string>& names = r->kinematics->joint_names();
    for (std::size_t i = 0; i < names.size(); ++i) {
      const int link = r->built.joint_link[static_cast<std::size_t>(d.joint_index(names[i]))];
      r->arm_links.push_back(link);
      mb->setJointPos(link, q(static_cast<Eigen::Index>(i)));
      // The low-level joint controller: a velocity motor whose impulse per step is bounded by
      // the joint's effort limit, and Bullet's hard limit behind the controller's soft one.
      const auto e = static_cast<Eigen::Index>(i);
      auto motor = std::make_unique<btMultiBodyJointMotor>(mb, link, 0.0, r->kinematics->effort_limits()(e) * dt);
      r->arm_motors.push_back(motor.get());
      constraints.push_back(std::move(motor));
      constraints.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(
          mb, link, r->kinematics->lower_limits()(e), r->kinematics->upper_limits()(e)));
    }
  }
  robot = std::move(r);
  if (!setup_gripper(error)) {
    constraints.clear();  // none was added to the world yet
    for (auto& c : robot->built.colliders) world->removeCollisionObject(c.get());
    world->removeMultiBody(robot->built.body.get());
    robot.reset();
    return false;
  }
  for (auto& c : constraints) world->addMultiBodyConstraint(c.get());
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  mb->forwardKinematics(scratch_q, scratch_v);
  mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
  return true;
}

void PhysicsWorld::Impl::control_robot() {
  if (!robot) return;
  RobotState& r = *robot;
  btMultiBody* mb = r.built.body.get();
  const double dt = settings.time_step_s;
  control_gripper();

  const Eigen::Isometry3d tcp_now =
      robot->spec.mode == RobotMode::arm ? body_pose(r.tcp_body) * r.body_T_tcp : r.floating_tcp;
  if (!r.screw.four_dof) r.axis_held = false;
  if (r.screw.four_dof && !r.axis_held) {
    r.held_axis_world = tcp_now.linear().col(2);  // the approach axis when 4-d.o.f. began
    r.axis_held = true;
  }
  const Eigen::Matrix<double, 6, 1> screw = r.resolved_rate.to_world(r.screw, tcp_now.linear(), r.held_axis_world);

  if (r.spec.mode == RobotMode::floating_gripper) {
    // Base velocity for the step, less the gravity Bullet adds to the whole body before the
    // contacts are solved, so that the solver sees the gripper move exactly at the command.
    const Eigen::Isometry3d base = body_pose(-1);
    const Eigen::Vector3d w = screw.tail<3>();
    const Eigen::Vector3d v_com = screw.head<3>() + w.cross(base.translation() - tcp_now.translation());
    mb->setBaseVel(to_bullet(Eigen::Vector3d(v_com - settings.gravity_m_s2 * dt)));
    mb->setBaseOmega(to_bullet(w));
    Eigen::Isometry3d next = r.floating_tcp;
    next.translation() += screw.head<3>() * dt;
    next.linear() = exp_so3(w * dt) * r.floating_tcp.linear();
    r.floating_tcp = next;
    return;
  }

  const int n = r.kinematics->joint_count();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q(i) = mb->getJointPos(r.arm_links[static_cast<std::size_t>(i)]);
  Eigen::VectorXd qdot;
  if (r.joint_velocity_command) {
    qdot = r.joint_velocity_command->cwiseMax(-r.kinematics->velocity_limits()).cwiseMin(r.kinematics->velocity_limits());
    r.last = ResolvedRateResult{};
    r.last.joint_velocities = qdot;
  } else {
    const Eigen::Matrix3d world_R_base = r.spec.base_pose.linear();
    Jacobian j = r.kinematics->jacobian(q);
    j.topRows<3>() = world_R_base * j.topRows<3>();
    j.bottomRows<3>() = world_R_base * j.bottomRows<3>();
    r.last = r.resolved_rate.compute(j, screw, q, r.kinematics->lower_limits(), r.kinematics->upper_limits(),
                                     r.kinematics->velocity_limits());
    qdot = r.last.joint_velocities;
  }
  for (int i = 0; i < n; ++i) r.arm_motors[static_cast<std::size_t>(i)]->setVelocityTarget(qdot(i), 1.0);
}

void PhysicsWorld::Impl::after_step() {
  if (!robot || robot->spec.mode != RobotMode::floating_gripper) return;
  // Kinematic: the pose is the integrated command, whatever the contacts did to the base.
  RobotState& r = *robot;
  btMultiBody* mb = r.built.body.get();
  const Eigen::Isometry3d base = r.floating_tcp * r.body_T_tcp.inverse();
  mb->setBaseWorldTransform(to_bullet(base));
  const Eigen::Matrix<double, 6, 1> screw = r.resolved_rate.to_world(r.screw, r.floating_tcp.linear(), r.held_axis_world);
  const Eigen::Vector3d w = screw.tail<3>();
  mb->setBaseVel(to_bullet(Eigen::Vector3d(screw.head<3>() + w.cross(base.translation() - r.floating_tcp.translation()))));
  mb->setBaseOmega(to_bullet(w));
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  mb->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
}

bool PhysicsWorld::load_robot(const RobotSpec& spec, std::string* error) { return impl_->load_robot(spec, error); }
bool PhysicsWorld::has_robot() const { return impl_->robot != nullptr; }
RobotMode PhysicsWorld::robot_mode() const { return impl_->robot ? impl_->robot->spec.mode : RobotMode::arm; }

void PhysicsWorld::command_screw(const EndEffectorScrew& screw) {
  if (!impl_->robot) return;
  impl_->robot->screw = sanitised(screw);
  impl_->robot->joint_velocity_command.reset();
}

void PhysicsWorld::command_joint_velocities(const Eigen::VectorXd& velocities_rad_s) {
  RobotState* r = impl_->robot.get();
  if (!r || !r->kinematics || velocities_rad_s.size() != r->kinematics->joint_count() || !velocities_rad_s.allFinite())
    return;
  r->joint_velocity_command = velocities_rad_s;
}

void PhysicsWorld::set_floating_tcp_pose(const Eigen::Isometry3d& world_T_tcp) {
  RobotState* r = impl_->robot.get();
  if (!r || r->spec.mode != RobotMode::floating_gripper || !world_T_tcp.matrix().allFinite()) return;
  r->floating_tcp = world_T_tcp;
  r->screw = EndEffectorScrew{};
  impl_->after_step();
}

Eigen::Isometry3d PhysicsWorld::tcp_pose() const {
  if (!impl_->robot) return Eigen::Isometry3d::Identity();
  return impl_->body_pose(impl_->robot->tcp_body) * impl_->robot->body_T_tcp;
}

Jacobian PhysicsWorld::bullet_tcp_jacobian() const {
  const RobotState* r = impl_->robot.get();
  if (!r || !r->kinematics) return Jacobian(6, 0);
  const btMultiBody* mb = r->built.body.get();
  const int n = r->kinematics->joint_count();
  const btVector3 point = to_bullet(Eigen::Vector3d(tcp_pose().translation()));
  std::vector<btScalar> row(static_cast<std::size_t>(6 + mb->getNumDofs()));
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  Jacobian j(6, n);
  for (int k = 0; k < 6; ++k) {
    btVector3 lin(0, 0, 0), ang(0, 0, 0);
    (k < 3 ? lin : ang)[k % 3] = 1.0;
    mb->fillConstraintJacobianMultiDof(r->tcp_body, point, ang, lin, row.data(), scratch_r, scratch_v, scratch_m);
    for (int i = 0; i < n; ++i)
      j(k, i) = row[static_cast<std::size_t>(6 + mb->getLink(r->arm_links[static_cast<std::size_t>(i)]).m_dofOffset)];
  }
  return j;
}

Jacobian PhysicsWorld::kdl_tcp_jacobian() const {
  const RobotState* r = impl_->robot.get();
  if (!r || !r->kinematics) return Jacobian(6, 0);
  Jacobian j = r->kinematics->jacobian(joint_state().position);
  const Eigen::Matrix3d rot = r->spec.base_pose.linear();
  j.topRows<3>() = rot * j.topRows<3>();
  j.bottomRows<3>() = rot * j.bottomRows<3>();
  return j;
}

Eigen::Isometry3d PhysicsWorld::kdl_tcp_pose() const {
  const RobotState* r = impl_->robot.get();
  if (!r || !r->kinematics) return Eigen::Isometry3d::Identity();
  return r->spec.base_pose * r->kinematics->forward(joint_state().position);
}

Eigen::Matrix<double, 6, 1> PhysicsWorld::tcp_velocity() const {
  Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
  const RobotState* r = impl_->robot.get();
  if (!r) return v;
  const btMultiBody* mb = r->built.body.get();
  if (r->kinematics) {
    v = bullet_tcp_jacobian() * joint_state().velocity;
    return v;
  }
  const Eigen::Vector3d w = to_eigen(mb->getBaseOmega());
  v << to_eigen(mb->getBaseVel()) + w.cross(tcp_pose().translation() - to_eigen(mb->getBasePos())), w;
  return v;
}

Eigen::Matrix<double, 6, 1> PhysicsWorld::tcp_velocity_in_e() const {
  const Eigen::Matrix3d rt = tcp_pose().linear().transpose();
  const Eigen::Matrix<double, 6, 1> v = tcp_velocity();
  Eigen::Matrix<double, 6, 1> out;
  out << rt * v.head<3>(), rt * v.tail<3>();
  return out;
}

JointState PhysicsWorld::joint_state() const {
  JointState s;
  const RobotState* r = impl_->robot.get();
  if (!r || !r->kinematics) return s;
  const btMultiBody* mb = r->built.body.get();
  const int n = r->kinematics->joint_count();
  s.names = r->kinematics->joint_names();
  s.position.resize(n);
  s.velocity.resize(n);
  for (int i = 0; i < n; ++i) {
    s.position(i) = mb->getJointPos(r->arm_links[static_cast<std::size_t>(i)]);
    s.velocity(i) = mb->getJointVel(r->arm_links[static_cast<std::size_t>(i)]);
  }
  s.lower = r->kinematics->lower_limits();
  s.upper = r->kinematics->upper_limits();
  s.velocity_limit = r->kinematics->velocity_limits();
  s.effort_limit = r->kinematics->effort_limits();
  return s;
}

const ResolvedRateResult& PhysicsWorld::last_resolved_rate() const {
  static const ResolvedRateResult kNone;
  return impl_->robot ? impl_->robot->last : kNone;
}

std::vector<RobotShape> PhysicsWorld::robot_shapes() const {
  std::vector<RobotShape> out;
  const RobotState* r = impl_->robot.get();
  if (!r) return out;
  const RobotDescription& d = r->description;
  for (std::size_t l = 0; l < d.links.size(); ++l) {
    const int body = r->built.link_body[l];
    if (body == -2) continue;
    const Eigen::Isometry3d world_T_link = impl_->body_pose(body) * r->built.body_T_link[l];
    for (const CollisionShape& c : d.links[l].collisions) {
      RobotShape s;
      s.link = d.links[l].name;
      s.kind = static_cast<RobotShape::Kind>(c.kind);
      s.size_m = c.size_m;
      s.world_pose = world_T_link * c.origin;
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace agarre::sim
