// RobotDescription -> btMultiBody (the Debian Bullet has no URDF importer): one Bullet link per
// movable joint or massive fixed child, massless fixed children (flange, tcp) merged into their
// parent as frames. A Bullet link's frame is its centre of mass with the principal axes of its
// inertia (Bullet takes a diagonal inertia).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "agarre/sim/robot_description.hpp"

namespace agarre::sim {

struct BuiltMultiBody {
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  // Per description link: its Bullet link (-1: the base; -2: not in the built subtree) and the
  // pose of the URDF link frame in that Bullet link's frame.
  std::vector<int> link_body;
  std::vector<Eigen::Isometry3d> body_T_link;
  std::vector<int> joint_link;  // per description joint: its Bullet link, or -1
  std::vector<std::string> bullet_link_names;  // per Bullet link: the URDF link
  std::string base_name;
};

struct MultiBodyOptions {
  double margin_m = 0.0005;
  double friction = 1.0;
  double spinning_friction = 0.0;
  bool friction_anchors = true;
};

// The subtree of `root_link`, its URDF frame at `world_T_root`; fixed or floating base. Adds the
// multibody and its colliders to `world` (collision group default). False with `error` set.
bool build_multibody(const RobotDescription& robot, int root_link, bool fixed_base,
                     const Eigen::Isometry3d& world_T_root, const MultiBodyOptions& options,
                     btMultiBodyDynamicsWorld* world, BuiltMultiBody* out, std::string* error);

}  // namespace agarre::sim
