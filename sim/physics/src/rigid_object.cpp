// Uniform prism mass properties by summing each convex piece's triangles (a fan from its first
// vertex): area moments of a triangle, extruded by the thickness.
#include "agarre/sim/rigid_object.hpp"

namespace agarre::sim {

void set_uniform_mass_properties(RigidObjectSpec* spec, double density_kg_m3) {
  const double t = spec->thickness_m;
  double area = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();   // ∫ x dA
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();  // ∫ x xᵀ dA about the origin
  for (const ConvexPiece& piece : spec->pieces) {
    const Ring& v = piece.vertices;
    for (std::size_t i = 1; i + 1 < v.size(); ++i) {
      const Eigen::Vector2d& a = v[0];
      const Eigen::Vector2d& b = v[i];
      const Eigen::Vector2d& c = v[i + 1];
      const double a2 = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      area += a2;
      first += a2 * (a + b + c) / 3.0;
      // ∫ x xᵀ over a triangle = A/12 (Σ v vᵀ + (Σ v)(Σ v)ᵀ)
      const Eigen::Vector2d s = a + b + c;
      second += a2 / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
  }
  const double mass = density_kg_m3 * area * t;
  const Eigen::Vector2d c = first / area;
  const Eigen::Matrix2d central = density_kg_m3 * t * (second - area * c * c.transpose());  // ρ t ∫ x' x'ᵀ
  spec->mass_kg = mass;
  spec->centre_of_mass_m = Eigen::Vector3d(c.x(), c.y(), t / 2.0);
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  inertia(0, 0) = central(1, 1) + mass * t * t / 12.0;
  inertia(1, 1) = central(0, 0) + mass * t * t / 12.0;
  inertia(2, 2) = central(0, 0) + central(1, 1);
  inertia(0, 1) = inertia(1, 0) = -central(0, 1);
  spec->inertia_about_com_kg_m2 = inertia;
}

}  // namespace agarre::sim
