// URDF -> RobotDescription with urdfdom (thesis §1.2.1). urdfdom reports its errors through
// console_bridge; they are captured here so that the caller gets one sentence, not a log line.
#include "agarre/sim/robot_description.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

namespace agarre::sim {
namespace {

// Collects urdfdom's messages while a parse runs (console_bridge's handler is process-wide).
class CapturedLog final : public console_bridge::OutputHandler {
 public:
  CapturedLog() { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN && text_.empty()) text_ = text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

bool fail(std::string* error, const std::string& text) {
  if (error) *error = text;
  return false;
}

bool convert_collision(const std::string& where, const urdf::Collision& collision, CollisionShape* shape,
                       std::string* error) {
  shape->origin = to_isometry(collision.origin);
  const urdf::Geometry* geometry = collision.geometry.get();
  if (!geometry) return fail(error, where + " has a collision without geometry");
  switch (geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*geometry);
      shape->kind = CollisionShape::Kind::box;
      shape->size_m = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*geometry);
      shape->kind = CollisionShape::Kind::cylinder;
      shape->size_m = Eigen::Vector3d(c.radius, c.length, 0.0);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*geometry);
      shape->kind = CollisionShape::Kind::sphere;
      shape->size_m = Eigen::Vector3d(s.radius, 0.0, 0.0);
      break;
    }
    default:
      return fail(error, where + " has a mesh collision shape; only box, cylinder and sphere are supported");
  }
  if (!shape->size_m.allFinite() || (shape->size_m.array() < 0.0).any() || shape->size_m.maxCoeff() <= 0.0)
    return fail(error, where + " has a collision shape with a zero, negative or non-finite size");
  return true;
}

bool convert_link(const std::string& source, const urdf::Link& in, LinkDescription* out, std::string* error) {
  const std::string where = source + ": link '" + in.name + "'";
  out->name = in.name;
  if (in.inertial) {
    const urdf::Inertial& i = *in.inertial;
    out->mass_kg = i.mass;
    out->inertial_origin = to_isometry(i.origin);
    out->inertia_kg_m2 << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
    if (!std::isfinite(i.mass) || i.mass < 0.0) return fail(error, where + " has a negative or non-finite mass");
    if (i.mass > 0.0) {
      const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(out->inertia_kg_m2).eigenvalues();
      if (!out->inertia_kg_m2.allFinite() || moments.minCoeff() <= 0.0)
        return fail(error, where + " has an inertia that is not positive definite");
    }
  }
  for (const auto& collision : in.collision_array) {
    if (!collision) continue;
    CollisionShape shape;
    if (!convert_collision(where, *collision, &shape, error)) return false;
    out->collisions.push_back(shape);
  }
  return true;
}

bool convert_joint(const std::string& source, const urdf::Joint& in, JointDescription* out, std::string* error) {
  const std::string where = source + ": joint '" + in.name + "'";
  out->name = in.name;
  out->origin = to_isometry(in.parent_to_joint_origin_transform);
  switch (in.type) {
    case urdf::Joint::FIXED: out->type = JointType::fixed; return true;
    case urdf::Joint::REVOLUTE: out->type = JointType::revolute; break;
    case urdf::Joint::PRISMATIC: out->type = JointType::prismatic; break;
    default:
      return fail(error, where + " is neither fixed, revolute nor prismatic (continuous, planar and floating joints "
                                 "are not supported)");
  }
  out->axis = Eigen::Vector3d(in.axis.x, in.axis.y, in.axis.z);
  if (!out->axis.allFinite() || out->axis.norm() < 1e-9) return fail(error, where + " has a zero axis");
  out->axis.normalize();
  if (!in.limits) return fail(error, where + " has no <limit>: lower, upper, velocity and effort are required");
  out->lower = in.limits->lower;
  out->upper = in.limits->upper;
  out->velocity_limit = in.limits->velocity;
  out->effort_limit = in.limits->effort;
  if (!(out->lower < out->upper)) return fail(error, where + " has lower >= upper in <limit>");
  if (!(out->velocity_limit > 0.0) || !(out->effort_limit > 0.0))
    return fail(error, where + " needs positive velocity and effort in <limit>");
  return true;
}

}  // namespace

int RobotDescription::link_index(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link_name) return static_cast<int>(i);
  return -1;
}

int RobotDescription::joint_index(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  return -1;
}

std::vector<int> RobotDescription::joint_path(const std::string& from_link, const std::string& to_link,
                                              std::string* error) const {
  const int from = link_index(from_link);
  const int to = link_index(to_link);
  if (from < 0 || to < 0) {
    if (error) *error = source + " has no link '" + (from < 0 ? from_link : to_link) + "'";
    return {};
  }
  std::vector<int> path;
  for (int link = to; link != from;) {
    const int joint = links[static_cast<std::size_t>(link)].parent_joint;
    if (joint < 0) {
      if (error) *error = source + ": link '" + to_link + "' is not below link '" + from_link + "'";
      return {};
    }
    path.insert(path.begin(), joint);
    link = joints[static_cast<std::size_t>(joint)].parent_link;
  }
  return path;
}

Eigen::Isometry3d RobotDescription::zero_pose(int ancestor, int link) const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  while (link != ancestor && link >= 0) {
    const JointDescription& joint = joints[static_cast<std::size_t>(links[static_cast<std::size_t>(link)].parent_joint)];
    pose = joint.origin * pose;
    link = joint.parent_link;
  }
  return pose;
}

std::optional<RobotDescription> parse_robot_description(const std::string& urdf_text, const std::string& source,
                                                         std::string* error) {
  urdf::ModelInterfaceSharedPtr model;
  {
    CapturedLog log;
    model = urdf::parseURDF(urdf_text);
    if (!model) {
      fail(error, source + " is not a valid URDF" + (log.text().empty() ? std::string() : ": " + log.text()));
      return std::nullopt;
    }
  }
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) {
    fail(error, source + " has no root link");
    return std::nullopt;
  }
  RobotDescription robot;
  robot.name = model->getName();
  robot.source = source;
  // Depth-first from the root, so that every parent precedes its children.
  std::function<bool(const urdf::Link&, int)> visit = [&](const urdf::Link& link, int parent_joint) {
    LinkDescription out;
    if (!convert_link(source, link, &out, error)) return false;
    out.parent_joint = parent_joint;
    const int index = static_cast<int>(robot.links.size());
    robot.links.push_back(out);
    for (const auto& child : link.child_links) {
      const urdf::Joint& joint = *child->parent_joint;
      JointDescription j;
      if (!convert_joint(source, joint, &j, error)) return false;
      j.parent_link = index;
      const int joint_index = static_cast<int>(robot.joints.size());
      robot.joints.push_back(j);
      robot.joints.back().child_link = static_cast<int>(robot.links.size());
      if (!visit(*child, joint_index)) return false;
    }
    return true;
  };
  if (!visit(*root, -1)) return std::nullopt;
  return robot;
}

std::optional<RobotDescription> load_robot_description(const std::string& urdf_path, std::string* error) {
  std::ifstream file(urdf_path);
  if (!file) {
    fail(error, "cannot open the robot description '" + urdf_path + "'");
    return std::nullopt;
  }
  std::ostringstream text;
  text << file.rdbuf();
  return parse_robot_description(text.str(), urdf_path, error);
}

}  // namespace agarre::sim
