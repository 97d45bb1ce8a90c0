// See multibody_builder.hpp. Bullet's setup* calls want, for a link at q = 0: the rotation from
// the parent's frame to its own, the pivot in the parent's frame and the centre of mass seen from
// the pivot in its own frame (btMultiBody.h), all derived here from the URDF joint origins.
#include "multibody_builder.hpp"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <Eigen/Eigenvalues>

namespace agarre::sim {
namespace {

btTransform bt(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()),
                     btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}
btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }

// The centre-of-mass frame with principal axes, in the link frame, and the principal moments.
void principal_frame(const LinkDescription& link, Eigen::Isometry3d* com, Eigen::Vector3d* moments) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(link.inertia_kg_m2);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);  // a rotation, not a reflection
  *com = link.inertial_origin;
  com->linear() = link.inertial_origin.linear() * axes;
  *moments = eig.eigenvalues();
}

std::unique_ptr<btCollisionShape> make_shape(const CollisionShape& s, double margin) {
  std::unique_ptr<btCollisionShape> shape;
  switch (s.kind) {
    case CollisionShape::Kind::box: shape = std::make_unique<btBoxShape>(bt(s.size_m / 2.0)); break;
    case CollisionShape::Kind::cylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(s.size_m.x(), s.size_m.x(), s.size_m.y() / 2.0));
      break;
    case CollisionShape::Kind::sphere: return std::make_unique<btSphereShape>(s.size_m.x());
  }
  // Boxes and cylinders keep their size (the margin is inside). Boxes get no polyhedral features:
  // with them, SAT finger/hull contacts penetrated 1.7 mm instead of 0.1 mm (docs/sim.md).
  shape->setMargin(margin);
  return shape;
}

}  // namespace

bool build_multibody(const RobotDescription& robot, int root_link, bool fixed_base,
                     const Eigen::Isometry3d& world_T_root, const MultiBodyOptions& options,
                     btMultiBodyDynamicsWorld* world, BuiltMultiBody* out, std::string* error) {
  const std::size_t link_count = robot.links.size();
  out->link_body.assign(link_count, -2);
  out->body_T_link.assign(link_count, Eigen::Isometry3d::Identity());
  out->joint_link.assign(robot.joints.size(), -1);
  std::vector<Eigen::Isometry3d> com(link_count, Eigen::Isometry3d::Identity());
  std::vector<Eigen::Vector3d> moments(link_count, Eigen::Vector3d::Zero());
  std::vector<int> new_links;  // description links that get a Bullet link, in creation order

  const auto root = static_cast<std::size_t>(root_link);
  const LinkDescription& base = robot.links[root];
  if (base.mass_kg > 0.0) {
    principal_frame(base, &com[root], &moments[root]);
  } else if (!fixed_base) {
    if (error) *error = robot.source + ": link '" + base.name + "' needs a mass to be a floating base";
    return false;
  }
  out->link_body[root] = -1;
  out->body_T_link[root] = com[root].inverse();
  out->base_name = base.name;
  for (std::size_t c = root + 1; c < link_count; ++c) {
    const LinkDescription& link = robot.links[c];
    if (link.parent_joint < 0) continue;
    const JointDescription& joint = robot.joints[static_cast<std::size_t>(link.parent_joint)];
    const auto p = static_cast<std::size_t>(joint.parent_link);
    if (out->link_body[p] == -2) continue;  // not below the root
    if (joint.type == JointType::fixed && link.mass_kg == 0.0) {
      out->link_body[c] = out->link_body[p];
      out->body_T_link[c] = out->body_T_link[p] * joint.origin;
      continue;
    }
    if (link.mass_kg <= 0.0) {
      if (error) *error = robot.source + ": link '" + link.name + "' moves (joint '" + joint.name + "') but has no mass";
      return false;
    }
    principal_frame(link, &com[c], &moments[c]);
    out->link_body[c] = static_cast<int>(new_links.size());
    out->body_T_link[c] = com[c].inverse();
    out->joint_link[static_cast<std::size_t>(link.parent_joint)] = out->link_body[c];
    new_links.push_back(static_cast<int>(c));
  }

  const double base_mass = base.mass_kg > 0.0 ? base.mass_kg : 1.0;  // a fixed base's mass is unused
  const Eigen::Vector3d base_inertia = base.mass_kg > 0.0 ? moments[root] : Eigen::Vector3d::Ones();
  out->body = std::make_unique<btMultiBody>(static_cast<int>(new_links.size()), base_mass, bt(base_inertia),
                                            fixed_base, false);
  btMultiBody* mb = out->body.get();
  for (std::size_t k = 0; k < new_links.size(); ++k) {
    const auto c = static_cast<std::size_t>(new_links[k]);
    const LinkDescription& link = robot.links[c];
    const JointDescription& joint = robot.joints[static_cast<std::size_t>(link.parent_joint)];
    const auto p = static_cast<std::size_t>(joint.parent_link);
    const Eigen::Isometry3d parent_T_joint = out->body_T_link[p] * joint.origin;  // parent COM frame
    const Eigen::Isometry3d parent_T_com = parent_T_joint * com[c];
    const Eigen::Quaterniond parent_to_this(parent_T_com.linear().transpose());
    const btQuaternion rot(parent_to_this.x(), parent_to_this.y(), parent_to_this.z(), parent_to_this.w());
    const btVector3 pivot_in_parent = bt(Eigen::Vector3d(parent_T_joint.translation()));
    const btVector3 pivot_to_com = bt(Eigen::Vector3d(com[c].linear().transpose() * com[c].translation()));
    const btVector3 axis = bt(Eigen::Vector3d(com[c].linear().transpose() * joint.axis));
    const int parent = out->link_body[p];
    const int i = static_cast<int>(k);
    switch (joint.type) {
      case JointType::revolute:
        mb->setupRevolute(i, link.mass_kg, bt(moments[c]), parent, rot, axis, pivot_in_parent, pivot_to_com, true);
        break;
      case JointType::prismatic:
        mb->setupPrismatic(i, link.mass_kg, bt(moments[c]), parent, rot, axis, pivot_in_parent, pivot_to_com, true);
        break;
      case JointType::fixed:
        mb->setupFixed(i, link.mass_kg, bt(moments[c]), parent, rot, pivot_in_parent, pivot_to_com);
        break;
    }
    out->bullet_link_names.push_back(link.name);
  }
  mb->setBaseWorldTransform(bt(world_T_root * com[root]));
  mb->finalizeMultiDof();
  // No artificial damping and no sleeping: the motors decide the motion.
  mb->setLinearDamping(0.0);
  mb->setAngularDamping(0.0);
  mb->setHasSelfCollision(false);
  mb->setUseGyroTerm(true);
  world->addMultiBody(mb);

  for (int b = -1; b < static_cast<int>(new_links.size()); ++b) {
    auto compound = std::make_unique<btCompoundShape>();
    for (std::size_t l = 0; l < link_count; ++l) {
      if (out->link_body[l] != b) continue;
      for (const CollisionShape& s : robot.links[l].collisions) {
        out->shapes.push_back(make_shape(s, options.margin_m));
        compound->addChildShape(bt(out->body_T_link[l] * s.origin), out->shapes.back().get());
      }
    }
    if (compound->getNumChildShapes() == 0) continue;
    auto collider = std::make_unique<btMultiBodyLinkCollider>(mb, b);
    collider->setCollisionShape(compound.get());
    collider->setFriction(options.friction);
    collider->setSpinningFriction(options.spinning_friction);
    collider->setUserIndex(3);  // BodyKind kRobot
    collider->setUserIndex2(b);
    if (options.friction_anchors)
      collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    world->addCollisionObject(collider.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    // A fixed base is static: no contacts with the (static) table.
    if (b < 0 && fixed_base)
      collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    if (b < 0) mb->setBaseCollider(collider.get());
    else mb->getLink(b).m_collider = collider.get();
    out->shapes.push_back(std::move(compound));
    out->colliders.push_back(std::move(collider));
  }
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  mb->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  return true;
}

}  // namespace agarre::sim
