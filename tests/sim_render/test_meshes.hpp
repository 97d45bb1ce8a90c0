// Meshes for the renderer's tests, made here so that the tests do not depend on sim/geometry:
// a box, a cylinder (an extruded disk) and a horizontal square, all with flat normals.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "agarre/sim/mesh.hpp"

namespace agarre::sim::test {

// An axis-aligned box centred on the origin of its frame in x and y, from z = 0 to z = size.z().
TriangleMesh box(const Eigen::Vector3d& size_m);
// A prism over a regular polygon of `segments` sides inscribed in the circle of radius_m, from
// z = 0 to z = height_m.
TriangleMesh cylinder(double radius_m, double height_m, int segments);
// The square [-half, half]^2 at z = 0, facing +z.
TriangleMesh plane(double half_side_m);

// The vertices of a mesh in double, for analytic projections.
std::vector<Eigen::Vector3d> vertices(const TriangleMesh& mesh);

}  // namespace agarre::sim::test
