// Meshes of the robot's collision shapes (box, cylinder, sphere) for the renderer, in the
// shape's frame as robot_description.hpp defines it (centred; a cylinder's axis along z).
#pragma once

#include "agarre/sim/mesh.hpp"
#include "agarre/sim/physics_types.hpp"

namespace agarre::sim {

TriangleMesh robot_shape_mesh(const RobotShape& shape);
// A box centred on its frame, full sizes along x, y, z.
TriangleMesh box_mesh(const Eigen::Vector3d& size_m);

}  // namespace agarre::sim
