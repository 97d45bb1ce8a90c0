// Inputs and outputs of the physics world (thesis §1.2.1, §6.6): settings, the robot to load,
// joint and gripper states, contacts, and the robot's shapes for the renderer. SI units, world
// frame Z up with the table top at z = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace agarre::sim {

// Every value is explained in docs/sim.md ("Physics settings").
struct PhysicsSettings {
  double time_step_s = 1.0 / 240.0;
  int solver_iterations = 150;
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -9.81);
  Eigen::Vector3d table_size_m = Eigen::Vector3d(1.6, 1.2, 0.05);  // top at z = 0
  Eigen::Vector2d table_centre_m = Eigen::Vector2d(0.35, 0.0);
  double table_friction = 0.6;
  double finger_friction = 1.0;
  double finger_spinning_friction = 0.2;  // torsional; times the object's (0.05): 1 cm, about a pad's contact radius
  double collision_margin_m = 0.0005;  // hulls, table and robot shapes
  bool friction_anchors = true;        // CF_HAS_FRICTION_ANCHOR on objects and fingers
  bool sat_convex = true;              // dispatchInfo.m_enableSatConvex
};

enum class RobotMode { arm, floating_gripper };

struct RobotSpec {
  std::string urdf_path;  // e.g. sim/robots/agarre_arm.urdf
  RobotMode mode = RobotMode::arm;
  // Arm: world_T_base_link. The default stands the arm on the table 0.1 m behind the workspace
  // x in [0.3, 0.7] m, y in [-0.25, 0.25] m (docs/sim.md gives the reach).
  Eigen::Isometry3d base_pose = Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.0, 0.0));
  // Arm: the initial tcp pose, reached by inverse kinematics from `home_joint_positions`
  // (an empty vector: the model's tool-down home). Floating: where the gripper starts.
  Eigen::Isometry3d initial_tcp_pose = tool_down(Eigen::Vector3d(0.5, 0.0, 0.25));
  Eigen::VectorXd home_joint_positions;
  double initial_opening_m = 0.09;
  std::string base_link = "base_link";
  std::string tcp_link = "tcp";
  std::string gripper_root_link = "palm";  // the floating mode's base
  std::string finger_joints[2] = {"finger_left_joint", "finger_right_joint"};  // +X_e, -X_e

  // A tcp pose pointing down (Z_e = -Z), X_e along the world X rotated by `yaw_rad` about Z.
  static Eigen::Isometry3d tool_down(const Eigen::Vector3d& position, double yaw_rad = 0.0);
};

struct JointState {
  std::vector<std::string> names;
  Eigen::VectorXd position, velocity, lower, upper, velocity_limit, effort_limit;
};

// A contact point between two bodies. Bodies are named "table", "object:<index>",
// "robot:<link>"; `index_*` is the object index for objects and -1 otherwise.
struct ContactPoint {
  std::string body_a, body_b;
  int index_a = -1, index_b = -1;
  Eigen::Vector3d point_world = Eigen::Vector3d::Zero();   // midway between the two surfaces
  Eigen::Vector3d normal_on_b = Eigen::Vector3d::Zero();   // world, from b towards a
  double distance_m = 0.0;                                 // negative: penetration
  double normal_force_n = 0.0;                             // applied impulse / time step
};

struct FingerSensing {
  std::vector<Eigen::Vector3d> points_world;  // touching points on this finger
  double normal_force_n = 0.0;                // summed
  int touched_object = -1;                    // object index of the largest force; -1 none
  bool touches_table = false;
  bool inner_face_contact = false;            // the touched object presses on the inner face
  double inner_face_force_n = 0.0;
};

struct GripperState {
  double width_m = 0.0;  // between the inner faces
  std::array<double, 2> finger_position_m{0.0, 0.0};  // half openings, left (+X_e) and right (-X_e)
  std::array<double, 2> finger_velocity_m_s{0.0, 0.0};
  std::array<FingerSensing, 2> fingers;
  int object_between = -1;  // both fingers touch this object on their inner faces; -1 none
  double max_width_m = 0.0;
};

struct RobotShape {
  enum class Kind { box, cylinder, sphere };
  std::string link;
  Kind kind = Kind::box;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // as CollisionShape::size_m
  Eigen::Isometry3d world_pose = Eigen::Isometry3d::Identity();
};

}  // namespace agarre::sim
