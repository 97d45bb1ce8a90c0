// The state behind PhysicsWorld: the Bullet world and what the robot, gripper and objects keep.
// Private to the library; the pieces are implemented in world.cpp, robot.cpp, gripper.cpp and
// contacts.cpp.
#pragma once

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <memory>
#include <optional>

#include "agarre/sim/arm_kinematics.hpp"
#include "agarre/sim/physics_world.hpp"
#include "agarre/sim/robot_description.hpp"
#include "multibody_builder.hpp"

namespace agarre::sim {

// btCollisionObject user indices: which kind of body (index 1) and which one (index 2).
enum BodyKind : int { kTable = 1, kObject = 2, kRobot = 3 };

struct ObjectBody {
  std::string name;
  std::unique_ptr<btRigidBody> body;
  Eigen::Isometry3d com_T_object = Eigen::Isometry3d::Identity();  // Bullet body frame -> object frame
};

enum class GripperMode { hold, open, close, width };

struct GripperControl {
  std::array<int, 2> link{-1, -1};  // Bullet link indices of the fingers
  std::array<btMultiBodyJointMotor*, 2> motor{nullptr, nullptr};
  double lower = 0.0, upper = 0.05, speed = 0.1, effort = 20.0;
  Eigen::Vector3d finger_box_m = Eigen::Vector3d::Zero();  // thickness (X), width (Y), length (Z)
  GripperMode mode = GripperMode::hold;
  double target_half_m = 0.0;
  double force_n = 10.0;
};

struct RobotState {
  RobotSpec spec;
  RobotDescription description;
  BuiltMultiBody built;
  std::optional<ArmKinematics> kinematics;  // arm mode
  std::vector<int> arm_links;               // Bullet link index of each kinematic joint
  std::vector<btMultiBodyJointMotor*> arm_motors;
  int tcp_body = -1;                         // Bullet link holding the tcp (-1 base)
  Eigen::Isometry3d body_T_tcp = Eigen::Isometry3d::Identity();
  GripperControl gripper;
  // Commands.
  EndEffectorScrew screw;
  std::optional<Eigen::VectorXd> joint_velocity_command;
  Eigen::Vector3d held_axis_world = -Eigen::Vector3d::UnitZ();
  bool axis_held = false;
  ResolvedRate resolved_rate;
  ResolvedRateResult last;
  Eigen::Isometry3d floating_tcp = Eigen::Isometry3d::Identity();  // the kinematic target
};

struct PhysicsWorld::Impl {
  PhysicsSettings settings;
  std::unique_ptr<btDefaultCollisionConfiguration> configuration;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btCollisionObject> table;
  std::vector<ObjectBody> objects;
  std::unique_ptr<RobotState> robot;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  double time_s = 0.0;
  double carried_s = 0.0;  // part of a step() not yet simulated
  long long steps = 0;

  ~Impl();
  // robot.cpp
  bool load_robot(const RobotSpec& spec, std::string* error);
  void control_robot();  // before every physics step
  void after_step();     // after it (floating mode: keep the kinematic pose)
  Eigen::Isometry3d body_pose(int body) const;  // Bullet link (-1: base) COM frame in the world
  // gripper.cpp
  bool setup_gripper(std::string* error);
  void control_gripper();
  GripperState gripper_state() const;
  // contacts.cpp
  std::vector<ContactPoint> contacts() const;
  void sense_fingers(GripperState* state) const;
};

Eigen::Isometry3d to_eigen(const btTransform& t);
btTransform to_bullet(const Eigen::Isometry3d& t);
inline Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
inline btVector3 to_bullet(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace agarre::sim
