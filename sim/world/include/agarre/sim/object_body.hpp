// The physics body of a library object: its collision pieces, thickness and mass properties as
// sim/geometry computed them (true area), at the identity pose with the object's friction.
#pragma once

#include "agarre/sim/object_model.hpp"
#include "agarre/sim/rigid_object.hpp"

namespace agarre::sim {

RigidObjectSpec body_of(const ObjectModel& model);

}  // namespace agarre::sim
