// The Bullet world of the simulation (thesis §1.2.1 set-up, §6.6 velocity-controlled robot): a
// table with its top at z = 0, rigid objects extruded from 2D outlines, and the robot, either the
// 6-d.o.f. arm with its parallel-jaw gripper or the gripper alone, floating. Fixed time step,
// deterministic: the same inputs give bit-identical trajectories. Bullet in double precision.
//
//   commands:  screw (e frame) | joint velocities | gripper open/close/width  --> [PhysicsWorld]
//   state:     time, object poses/velocities, tcp pose/velocity, joints, gripper, contacts <--
//
// Not thread-safe: one thread steps and queries a world; distinct worlds are independent.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agarre/sim/physics_types.hpp"
#include "agarre/sim/resolved_rate.hpp"
#include "agarre/sim/rigid_object.hpp"

namespace agarre::sim {

class PhysicsWorld final {
 public:
  // nullptr with `error` set when a setting is out of range.
  static std::unique_ptr<PhysicsWorld> create(const PhysicsSettings& settings, std::string* error);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const PhysicsSettings& settings() const;

  // --- Scene ---
  // The robot (once). False with `error` set (a sentence naming the file or parameter).
  bool load_robot(const RobotSpec& spec, std::string* error);
  bool has_robot() const;
  RobotMode robot_mode() const;
  // The object's index (0, 1, ...), or -1 with `error` set.
  int add_object(const RigidObjectSpec& spec, std::string* error);
  int object_count() const;
  const std::string& object_name(int object) const;
  // Teleports an object (zero velocity), e.g. to reset a scene.
  void set_object_pose(int object, const Eigen::Isometry3d& world_T_object);

  // --- Time ---
  // Advances by `duration_s` in fixed steps (the remainder is carried to the next call, so the
  // clock is exact); returns the number of physics steps taken. Commands act from every step.
  int step(double duration_s);
  int step_once();
  double time_s() const;
  long long step_count() const;

  // --- Robot commands (held until replaced) ---
  // The tcp velocity screw in e; arm: resolved-rate control at every physics step, floating:
  // the gripper follows it exactly (kinematic). Non-finite values count as zero.
  void command_screw(const EndEffectorScrew& screw);
  // Arm only: joint velocities for the joint motors directly (bypasses the resolved rate, not
  // the motors' effort limits nor the hard joint limits). Replaced by the next command_screw.
  void command_joint_velocities(const Eigen::VectorXd& velocities_rad_s);
  // Floating only: puts the gripper at a tcp pose (teleport, zero velocity).
  void set_floating_tcp_pose(const Eigen::Isometry3d& world_T_tcp);
  void open_gripper(double force_n = 10.0);
  void close_gripper(double force_n);
  void move_gripper_to(double width_m, double force_n);

  // --- Robot state ---
  Eigen::Isometry3d tcp_pose() const;                // world_T_e
  Eigen::Matrix<double, 6, 1> tcp_velocity() const;  // [v; ω] of the tcp, world frame
  Eigen::Matrix<double, 6, 1> tcp_velocity_in_e() const;
  JointState joint_state() const;                    // arm joints (empty in floating mode)
  const ResolvedRateResult& last_resolved_rate() const;  // of the last physics step (arm mode)
  GripperState gripper_state() const;
  std::vector<RobotShape> robot_shapes() const;      // every collision shape, world poses (for rendering)
  // Arm only: the Bullet Jacobian of the tcp (world frame, 6xN over the arm joints) from
  // btMultiBody::fillConstraintJacobianMultiDof, for the kinematics cross-check.
  Jacobian bullet_tcp_jacobian() const;
  // Arm only: KDL's Jacobian of the tcp in the world frame at the current joint positions.
  Jacobian kdl_tcp_jacobian() const;
  // Arm only: KDL's tcp pose in the world at the current joint positions.
  Eigen::Isometry3d kdl_tcp_pose() const;

  // --- Objects and contacts ---
  Eigen::Isometry3d object_pose(int object) const;              // world_T_object
  Eigen::Matrix<double, 6, 1> object_velocity(int object) const;  // [v of the centre of mass; ω], world
  std::vector<ContactPoint> contacts() const;                   // every touching point after the last step

 private:
  struct Impl;
  explicit PhysicsWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace agarre::sim
