#include "agarre/sim/object_body.hpp"

namespace agarre::sim {

RigidObjectSpec body_of(const ObjectModel& model) {
  RigidObjectSpec spec;
  spec.name = model.name;
  spec.pieces = model.pieces;
  spec.thickness_m = model.thickness_m;
  spec.mass_kg = model.mass.mass_kg;
  spec.centre_of_mass_m = model.mass.centre_of_mass_m;
  spec.inertia_about_com_kg_m2 = model.mass.inertia_kg_m2;
  spec.friction = model.friction;
  return spec;
}

}  // namespace agarre::sim
