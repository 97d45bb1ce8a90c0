// Mass, centre of mass and inertia of an object extruded from its silhouette (thesis §1.2.1),
// from the exact area moments of the polygon with holes (holes subtracted).
#pragma once

#include <Eigen/Core>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim {

// Area moments of the material (holes subtracted); second moments about the area centroid.
struct AreaMoments {
  double area_m2 = 0.0;
  Eigen::Vector2d centroid_m = Eigen::Vector2d::Zero();
  double ixx_m4 = 0.0;  // ∫ (y - cy)² dA
  double iyy_m4 = 0.0;  // ∫ (x - cx)² dA
  double ixy_m4 = 0.0;  // ∫ (x - cx)(y - cy) dA
};
AreaMoments area_moments(const PolygonWithHoles& shape);

// The prism of the shape between z = 0 and z = thickness, uniform density, in the shape's frame.
struct MassProperties {
  double mass_kg = 0.0;
  double volume_m3 = 0.0;
  Eigen::Vector3d centre_of_mass_m = Eigen::Vector3d::Zero();  // (cx, cy, thickness / 2)
  // Inertia tensor about the centre of mass, axes of the shape's frame (kg m²):
  // Ixx = ρt∫y'² + m t²/12, Iyy = ρt∫x'² + m t²/12, Izz = ρt∫(x'² + y'²), Ixy = -ρt∫x'y', Ixz = Iyz = 0.
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();
  // Its eigen-decomposition, for engines that want a diagonal inertia (Bullet): inertia =
  // principal_axes * diag(principal_moments) * principal_axesᵀ; the axes are a right-handed
  // rotation, moments ascending.
  Eigen::Vector3d principal_moments_kg_m2 = Eigen::Vector3d::Zero();
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();
  // The same for a body frame kept z-up: z is always principal (Ixz = Iyz = 0), so turning the
  // frame by principal_angle_rad about z makes the tensor diagonal, with
  // diag(planar_principal_moments_kg_m2) = Rz(θ)ᵀ inertia Rz(θ) (no ordering of the moments).
  double principal_angle_rad = 0.0;
  Eigen::Vector3d planar_principal_moments_kg_m2 = Eigen::Vector3d::Zero();
};
MassProperties prism_mass_properties(const PolygonWithHoles& shape, double thickness_m, double density_kg_m3);

}  // namespace agarre::sim
