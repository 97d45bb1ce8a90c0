// The robot read from its URDF (thesis §1.2.1, §6.6): links with mass, inertia and collision
// shapes, joints with their limits, in tree order. urdfdom parses the file; this plain copy is
// what the Bullet builder and the KDL kinematics both consume, so that they agree by design.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace agarre::sim {

enum class JointType { fixed, revolute, prismatic };

struct CollisionShape {
  enum class Kind { box, cylinder, sphere };
  Kind kind = Kind::box;
  // box: full sizes along x, y, z; cylinder: (radius, length, 0), axis z; sphere: (radius, 0, 0).
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // in the link frame
};

struct LinkDescription {
  std::string name;
  double mass_kg = 0.0;  // 0: a massless frame (merged into its parent by the Bullet builder)
  Eigen::Isometry3d inertial_origin = Eigen::Isometry3d::Identity();  // centre of mass frame, in the link frame
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();          // about the centre of mass, inertial axes
  std::vector<CollisionShape> collisions;
  int parent_joint = -1;  // index into RobotDescription::joints; -1 for the root
};

struct JointDescription {
  std::string name;
  JointType type = JointType::fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame at q = 0, in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();          // unit, in the joint (= child) frame
  double lower = 0.0, upper = 0.0;                          // rad or m
  double velocity_limit = 0.0;                              // rad/s or m/s
  double effort_limit = 0.0;                                // N m or N
};

struct RobotDescription {
  std::string name;
  std::string source;                  // the file (or the name given to the text), for messages
  std::vector<LinkDescription> links;  // links[0] is the root; a parent precedes its children
  std::vector<JointDescription> joints;

  // -1 when there is no such link / joint.
  int link_index(const std::string& link_name) const;
  int joint_index(const std::string& joint_name) const;
  // The joints from `from_link` (exclusive) down to `to_link`, root side first; empty with
  // `error` set when `to_link` is not below `from_link`.
  std::vector<int> joint_path(const std::string& from_link, const std::string& to_link, std::string* error) const;
  // Pose of `link` relative to `ancestor` with every movable joint at 0 (identity when equal).
  Eigen::Isometry3d zero_pose(int ancestor, int link) const;
};

// Reads a URDF file / text. Errors are sentences naming the file (and what is wrong: missing
// file, XML or URDF error, a joint other than fixed/revolute/prismatic, a mesh collision shape,
// a revolute or prismatic joint without limits, a negative mass...).
std::optional<RobotDescription> load_robot_description(const std::string& urdf_path, std::string* error);
std::optional<RobotDescription> parse_robot_description(const std::string& urdf_text, const std::string& source,
                                                         std::string* error);

}  // namespace agarre::sim
