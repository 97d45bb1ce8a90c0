// Contacts from the dispatcher's persistent manifolds after a step: every touching point, and
// per finger what it touches and how hard (normal force = applied impulse / time step), and
// whether an object is held between the two inner faces.
#include "world_impl.hpp"

namespace agarre::sim {
namespace {

constexpr double kTouching = 1e-3;      // m: points farther apart than this are only predicted
constexpr double kInnerFaceCos = 0.7;   // the normal within ~45° of the finger's closing axis

}  // namespace

std::vector<ContactPoint> PhysicsWorld::Impl::contacts() const {
  std::vector<ContactPoint> out;
  const auto name = [this](const btCollisionObject* o, int* index) -> std::string {
    *index = -1;
    switch (o->getUserIndex()) {
      case kTable: return "table";
      case kObject: *index = o->getUserIndex2(); return "object:" + std::to_string(*index);
      case kRobot: {
        const int b = o->getUserIndex2();
        return "robot:" + (b < 0 ? robot->built.base_name : robot->built.bullet_link_names[static_cast<std::size_t>(b)]);
      }
      default: return "unknown";
    }
  };
  const int manifolds = dispatcher->getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& pt = manifold->getContactPoint(p);
      if (pt.getDistance() > kTouching) continue;
      ContactPoint c;
      c.body_a = name(manifold->getBody0(), &c.index_a);
      c.body_b = name(manifold->getBody1(), &c.index_b);
      c.point_world = 0.5 * (to_eigen(pt.getPositionWorldOnA()) + to_eigen(pt.getPositionWorldOnB()));
      c.normal_on_b = to_eigen(pt.m_normalWorldOnB);
      c.distance_m = pt.getDistance();
      c.normal_force_n = pt.getAppliedImpulse() / settings.time_step_s;
      out.push_back(c);
    }
  }
  return out;
}

void PhysicsWorld::Impl::sense_fingers(GripperState* state) const {
  const GripperControl& g = robot->gripper;
  const btMultiBody* mb = robot->built.body.get();
  std::array<std::vector<double>, 2> force_per_object;
  const int manifolds = dispatcher->getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
    const btCollisionObject* bodies[2] = {manifold->getBody0(), manifold->getBody1()};
    for (int side = 0; side < 2; ++side) {
      const btCollisionObject* self = bodies[side];
      const btCollisionObject* other = bodies[1 - side];
      if (self->getUserIndex() != kRobot) continue;
      const int f = self->getUserIndex2() == g.link[0] ? 0 : self->getUserIndex2() == g.link[1] ? 1 : -1;
      if (f < 0) continue;
      FingerSensing& s = state->fingers[static_cast<std::size_t>(f)];
      // The finger's outward axis: +X_e for the left finger, -X_e for the right one.
      const Eigen::Vector3d outward =
          to_eigen(mb->localDirToWorld(g.link[static_cast<std::size_t>(f)],
                                       mb->getLink(g.link[static_cast<std::size_t>(f)]).getAxisBottom(0)));
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& pt = manifold->getContactPoint(p);
        if (pt.getDistance() > kTouching) continue;
        const double force = pt.getAppliedImpulse() / settings.time_step_s;
        // normalWorldOnB points from body 1 towards body 0: into the finger when it is body 0.
        const Eigen::Vector3d into_finger = (side == 0 ? 1.0 : -1.0) * to_eigen(pt.m_normalWorldOnB);
        s.points_world.push_back(to_eigen(side == 0 ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB()));
        s.normal_force_n += force;
        if (other->getUserIndex() == kTable) s.touches_table = true;
        if (other->getUserIndex() != kObject) continue;
        const auto object = static_cast<std::size_t>(other->getUserIndex2());
        auto& forces = force_per_object[static_cast<std::size_t>(f)];
        if (forces.size() <= object) forces.resize(object + 1, -1.0);
        forces[object] = std::max(forces[object], 0.0) + force;
        if (into_finger.dot(outward) > kInnerFaceCos) s.inner_face_force_n += force;
      }
    }
  }
  for (std::size_t f = 0; f < 2; ++f) {
    const auto& forces = force_per_object[f];
    FingerSensing& s = state->fingers[f];
    for (std::size_t o = 0; o < forces.size(); ++o)
      if (forces[o] >= 0.0 && (s.touched_object < 0 || forces[o] > forces[static_cast<std::size_t>(s.touched_object)]))
        s.touched_object = static_cast<int>(o);
    s.inner_face_contact = s.touched_object >= 0 && s.inner_face_force_n > 0.0;
  }
  const FingerSensing& left = state->fingers[0];
  const FingerSensing& right = state->fingers[1];
  if (left.inner_face_contact && right.inner_face_contact && left.touched_object == right.touched_object)
    state->object_between = left.touched_object;
}

}  // namespace agarre::sim
