// The Bullet world: table, objects, the fixed-step clock and the object queries (thesis §1.2.1).
// Objects are compounds of convex hull prisms with SAT contact generation and small margins, so
// that flat faces lie flat and resting contacts do not jitter (docs/sim.md, "Physics settings").
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "world_impl.hpp"

namespace agarre::sim {

Eigen::Isometry3d to_eigen(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  out.translation() = to_eigen(t.getOrigin());
  return out;
}

btTransform to_bullet(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), to_bullet(Eigen::Vector3d(t.translation())));
}

Eigen::Isometry3d RobotSpec::tool_down(const Eigen::Vector3d& position, double yaw_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d x(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  t.linear().col(0) = x;
  t.linear().col(1) = z.cross(x);
  t.linear().col(2) = z;
  t.translation() = position;
  return t;
}

namespace {

std::string check_settings(const PhysicsSettings& s) {
  if (!(s.time_step_s > 0.0 && s.time_step_s <= 0.02)) return "time_step_s must be in (0, 0.02] s";
  if (s.solver_iterations < 1 || s.solver_iterations > 10000) return "solver_iterations must be in [1, 10000]";
  if (!s.gravity_m_s2.allFinite()) return "gravity_m_s2 must be finite";
  if (!(s.table_size_m.minCoeff() > 0.0) || !s.table_size_m.allFinite()) return "table_size_m must be positive";
  if (!(s.collision_margin_m >= 0.0 && s.collision_margin_m <= 0.001))
    return "collision_margin_m must be in [0, 0.001] m (a larger margin inflates the hulls visibly)";
  if (!(s.table_friction >= 0.0) || !(s.finger_friction >= 0.0)) return "frictions must be non-negative";
  return {};
}

std::string check_object(const RigidObjectSpec& o) {
  const std::string where = "object '" + o.name + "': ";
  if (o.pieces.empty()) return where + "has no convex piece";
  for (const ConvexPiece& piece : o.pieces)
    if (piece.vertices.size() < 3) return where + "has a convex piece with fewer than 3 vertices";
  if (!(o.thickness_m > 0.0) || !std::isfinite(o.thickness_m)) return where + "thickness_m must be positive";
  if (!(o.mass_kg > 0.0) || !std::isfinite(o.mass_kg)) return where + "mass_kg must be positive";
  if (!o.centre_of_mass_m.allFinite()) return where + "centre_of_mass_m must be finite";
  const Eigen::Matrix3d& i = o.inertia_about_com_kg_m2;
  if (!i.allFinite() || (i - i.transpose()).norm() > 1e-9 * (1.0 + i.norm()) ||
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues().minCoeff() <= 0.0)
    return where + "inertia_about_com_kg_m2 must be symmetric positive definite";
  if (!(o.friction >= 0.0) || !(o.rolling_friction >= 0.0) || !(o.restitution >= 0.0 && o.restitution <= 1.0))
    return where + "friction and rolling_friction must be non-negative, restitution in [0, 1]";
  if (!o.pose.matrix().allFinite()) return where + "pose must be finite";
  return {};
}

}  // namespace

PhysicsWorld::Impl::~Impl() {
  if (!world) return;
  for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
  if (robot) {
    for (auto& c : robot->built.colliders) world->removeCollisionObject(c.get());
    world->removeMultiBody(robot->built.body.get());
  }
  for (auto& o : objects) world->removeRigidBody(o.body.get());
  if (table) world->removeCollisionObject(table.get());
}

std::unique_ptr<PhysicsWorld> PhysicsWorld::create(const PhysicsSettings& settings, std::string* error) {
  const std::string problem = check_settings(settings);
  if (!problem.empty()) {
    if (error) *error = "physics settings: " + problem;
    return nullptr;
  }
  auto impl = std::make_unique<Impl>();
  Impl& w = *impl;
  w.settings = settings;
  w.configuration = std::make_unique<btDefaultCollisionConfiguration>();
  w.dispatcher = std::make_unique<btCollisionDispatcher>(w.configuration.get());
  w.broadphase = std::make_unique<btDbvtBroadphase>();
  w.solver = std::make_unique<btMultiBodyConstraintSolver>();
  w.world = std::make_unique<btMultiBodyDynamicsWorld>(w.dispatcher.get(), w.broadphase.get(), w.solver.get(),
                                                       w.configuration.get());
  w.world->setGravity(to_bullet(settings.gravity_m_s2));
  btContactSolverInfo& info = w.world->getSolverInfo();
  info.m_numIterations = settings.solver_iterations;
  w.world->getDispatchInfo().m_enableSatConvex = settings.sat_convex;

  // The table: a static box whose top face is z = 0.
  w.shapes.push_back(std::make_unique<btBoxShape>(to_bullet(Eigen::Vector3d(settings.table_size_m / 2.0))));
  w.shapes.back()->setMargin(settings.collision_margin_m);
  w.table = std::make_unique<btCollisionObject>();
  w.table->setCollisionShape(w.shapes.back().get());
  w.table->setWorldTransform(btTransform(btQuaternion::getIdentity(),
                                         btVector3(settings.table_centre_m.x(), settings.table_centre_m.y(),
                                                   -settings.table_size_m.z() / 2.0)));
  w.table->setFriction(settings.table_friction);
  w.table->setUserIndex(kTable);
  w.table->setUserIndex2(-1);
  w.world->addCollisionObject(w.table.get(), btBroadphaseProxy::StaticFilter,
                              btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
  return std::unique_ptr<PhysicsWorld>(new PhysicsWorld(std::move(impl)));
}

PhysicsWorld::PhysicsWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PhysicsWorld::~PhysicsWorld() = default;

const PhysicsSettings& PhysicsWorld::settings() const { return impl_->settings; }

int PhysicsWorld::add_object(const RigidObjectSpec& spec, std::string* error) {
  const std::string problem = check_object(spec);
  if (!problem.empty()) {
    if (error) *error = problem;
    return -1;
  }
  Impl& w = *impl_;
  // Bullet's body frame: the centre of mass with the principal axes of the inertia.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(spec.inertia_about_com_kg_m2);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  Eigen::Isometry3d object_T_com = Eigen::Isometry3d::Identity();
  object_T_com.linear() = axes;
  object_T_com.translation() = spec.centre_of_mass_m;
  const Eigen::Isometry3d com_T_object = object_T_com.inverse();

  auto compound = std::make_unique<btCompoundShape>();
  for (const ConvexPiece& piece : spec.pieces) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Eigen::Vector2d& v : piece.vertices) {
      hull->addPoint(btVector3(v.x(), v.y(), 0.0), false);
      hull->addPoint(btVector3(v.x(), v.y(), spec.thickness_m), false);
    }
    hull->recalcLocalAabb();
    hull->setMargin(w.settings.collision_margin_m);
    hull->initializePolyhedralFeatures();  // faces for SAT and clipping
    compound->addChildShape(to_bullet(com_T_object), hull.get());
    w.shapes.push_back(std::move(hull));
  }
  btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, compound.get(),
                                                to_bullet(Eigen::Vector3d(eig.eigenvalues())));
  info.m_startWorldTransform = to_bullet(spec.pose * object_T_com);
  info.m_friction = spec.friction;
  info.m_rollingFriction = spec.rolling_friction;
  info.m_spinningFriction = spec.spinning_friction;
  info.m_restitution = spec.restitution;
  info.m_linearDamping = 0.0;
  info.m_angularDamping = 0.0;
  ObjectBody object;
  object.name = spec.name;
  object.com_T_object = com_T_object;
  object.body = std::make_unique<btRigidBody>(info);
  object.body->setActivationState(DISABLE_DEACTIVATION);  // a sleeping object would ignore a finger
  if (w.settings.friction_anchors)
    object.body->setCollisionFlags(object.body->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  const int index = static_cast<int>(w.objects.size());
  object.body->setUserIndex(kObject);
  object.body->setUserIndex2(index);
  w.world->addRigidBody(object.body.get());
  w.shapes.push_back(std::move(compound));
  w.objects.push_back(std::move(object));
  return index;
}

int PhysicsWorld::object_count() const { return static_cast<int>(impl_->objects.size()); }
const std::string& PhysicsWorld::object_name(int object) const { return impl_->objects.at(static_cast<std::size_t>(object)).name; }

void PhysicsWorld::set_object_pose(int object, const Eigen::Isometry3d& world_T_object) {
  ObjectBody& o = impl_->objects.at(static_cast<std::size_t>(object));
  o.body->setWorldTransform(to_bullet(world_T_object * o.com_T_object.inverse()));
  o.body->setLinearVelocity(btVector3(0, 0, 0));
  o.body->setAngularVelocity(btVector3(0, 0, 0));
  o.body->setInterpolationWorldTransform(o.body->getWorldTransform());
}

Eigen::Isometry3d PhysicsWorld::object_pose(int object) const {
  const ObjectBody& o = impl_->objects.at(static_cast<std::size_t>(object));
  return to_eigen(o.body->getWorldTransform()) * o.com_T_object;
}

Eigen::Matrix<double, 6, 1> PhysicsWorld::object_velocity(int object) const {
  const ObjectBody& o = impl_->objects.at(static_cast<std::size_t>(object));
  Eigen::Matrix<double, 6, 1> v;
  v << to_eigen(o.body->getLinearVelocity()), to_eigen(o.body->getAngularVelocity());
  return v;
}

int PhysicsWorld::step_once() {
  Impl& w = *impl_;
  w.control_robot();
  // maxSubSteps = 0: exactly one step of the given length, no interpolation.
  w.world->stepSimulation(w.settings.time_step_s, 0, w.settings.time_step_s);
  w.after_step();
  ++w.steps;
  w.time_s = static_cast<double>(w.steps) * w.settings.time_step_s;
  return 1;
}

int PhysicsWorld::step(double duration_s) {
  if (!(duration_s > 0.0) || !std::isfinite(duration_s)) return 0;
  Impl& w = *impl_;
  w.carried_s += duration_s;
  // A small tolerance, so that 25 Hz ticks of 1/240 s steps do not lose a step to rounding.
  const auto n = static_cast<long long>(std::floor(w.carried_s / w.settings.time_step_s + 1e-9));
  for (long long i = 0; i < n; ++i) step_once();
  w.carried_s -= static_cast<double>(n) * w.settings.time_step_s;
  if (w.carried_s < 0.0) w.carried_s = 0.0;
  return static_cast<int>(n);
}

double PhysicsWorld::time_s() const { return impl_->time_s; }
long long PhysicsWorld::step_count() const { return impl_->steps; }

std::vector<ContactPoint> PhysicsWorld::contacts() const { return impl_->contacts(); }

}  // namespace agarre::sim
