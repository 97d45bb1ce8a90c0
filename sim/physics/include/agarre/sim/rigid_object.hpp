// A rigid object of the simulated scene (thesis §1.2.1: "the extrusion of its projected
// silhouette"): convex pieces of its outline extruded by a thickness, with the mass properties
// given by the caller (sim/geometry computes them from the true area, holes subtracted).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim {

// Object frame: x, y in the outline's plane, z up; the bottom face at z = 0, the top face at
// z = thickness (the sim/geometry ObjectModel convention). Pose = world_T_object.
struct RigidObjectSpec {
  std::string name;
  std::vector<ConvexPiece> pieces;  // counter-clockwise, metres, object frame; they may overlap (collision pieces)
  double thickness_m = 0.01;
  double mass_kg = 0.05;
  Eigen::Vector3d centre_of_mass_m = Eigen::Vector3d::Zero();     // object frame
  Eigen::Matrix3d inertia_about_com_kg_m2 = Eigen::Matrix3d::Zero();  // object axes; symmetric positive definite
  double friction = 0.8;          // Bullet multiplies the two bodies' coefficients
  double rolling_friction = 0.0;  // m (Bullet's rolling resistance)
  // Torsional friction about the contact normal (Bullet multiplies the two bodies' values): with
  // the fingers' it resists the object turning about the grasp line where the pads touch it
  // along lines or at points (ribbed or curved outlines), docs/sim.md.
  double spinning_friction = 0.05;
  double restitution = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// Convenience for tests and simple scenes: the mass properties of a uniform prism over convex
// pieces (pieces must not overlap), for a given density.
void set_uniform_mass_properties(RigidObjectSpec* spec, double density_kg_m3);

}  // namespace agarre::sim
