#include "agarre/sim/mass_properties.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace agarre::sim {

namespace {

// Raw moments of the region a ring encloses, about `origin`: ∫1, ∫x, ∫y, ∫x², ∫y², ∫xy
// (Green's theorem over the edges), made positive whatever the ring's orientation.
struct RawMoments {
  double a = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
};

RawMoments ring_moments(const Ring& ring, const Eigen::Vector2d& origin) {
  RawMoments m;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d p = ring[i] - origin;
    const Eigen::Vector2d q = ring[(i + 1) % n] - origin;
    const double c = p.x() * q.y() - q.x() * p.y();
    m.a += c / 2.0;
    m.sx += c * (p.x() + q.x()) / 6.0;
    m.sy += c * (p.y() + q.y()) / 6.0;
    m.sxx += c * (p.x() * p.x() + p.x() * q.x() + q.x() * q.x()) / 12.0;
    m.syy += c * (p.y() * p.y() + p.y() * q.y() + q.y() * q.y()) / 12.0;
    m.sxy += c * (p.x() * q.y() + 2.0 * p.x() * p.y() + 2.0 * q.x() * q.y() + q.x() * p.y()) / 24.0;
  }
  if (m.a < 0.0) m = {-m.a, -m.sx, -m.sy, -m.sxx, -m.syy, -m.sxy};
  return m;
}

}  // namespace

AreaMoments area_moments(const PolygonWithHoles& shape) {
  AreaMoments result;
  if (shape.outer.size() < 3) return result;
  const Eigen::Vector2d origin = shape.outer.front();
  RawMoments total = ring_moments(shape.outer, origin);
  for (const Ring& hole : shape.holes) {
    if (hole.size() < 3) continue;
    const RawMoments h = ring_moments(hole, origin);
    total.a -= h.a, total.sx -= h.sx, total.sy -= h.sy;
    total.sxx -= h.sxx, total.syy -= h.syy, total.sxy -= h.sxy;
  }
  if (total.a <= 0.0) return result;
  const Eigen::Vector2d c(total.sx / total.a, total.sy / total.a);
  result.area_m2 = total.a;
  result.centroid_m = origin + c;
  // Parallel-axis theorem back to the centroid.
  result.ixx_m4 = total.syy - total.a * c.y() * c.y();
  result.iyy_m4 = total.sxx - total.a * c.x() * c.x();
  result.ixy_m4 = total.sxy - total.a * c.x() * c.y();
  return result;
}

MassProperties prism_mass_properties(const PolygonWithHoles& shape, double thickness_m, double density_kg_m3) {
  MassProperties result;
  const AreaMoments moments = area_moments(shape);
  const double t = thickness_m;
  const double rho_t = density_kg_m3 * t;
  result.volume_m3 = moments.area_m2 * t;
  result.mass_kg = density_kg_m3 * result.volume_m3;
  result.centre_of_mass_m = {moments.centroid_m.x(), moments.centroid_m.y(), t / 2.0};
  const double slab = result.mass_kg * t * t / 12.0;  // ∫(z - t/2)² dm
  Eigen::Matrix3d& inertia = result.inertia_kg_m2;
  inertia(0, 0) = rho_t * moments.ixx_m4 + slab;
  inertia(1, 1) = rho_t * moments.iyy_m4 + slab;
  inertia(2, 2) = rho_t * (moments.ixx_m4 + moments.iyy_m4);
  inertia(0, 1) = inertia(1, 0) = -rho_t * moments.ixy_m4;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  result.principal_moments_kg_m2 = solver.eigenvalues();
  result.principal_axes = solver.eigenvectors();
  if (result.principal_axes.determinant() < 0.0) result.principal_axes.col(2) *= -1.0;
  // In-plane: tan 2θ = 2 I_xy / (I_xx - I_yy) for the tensor's own entries.
  const double a = inertia(0, 0), b = inertia(0, 1), c = inertia(1, 1);
  const double theta = 0.5 * std::atan2(2.0 * b, a - c);
  const double cs = std::cos(theta), sn = std::sin(theta);
  result.principal_angle_rad = theta;
  result.planar_principal_moments_kg_m2 = {a * cs * cs + 2.0 * b * sn * cs + c * sn * sn,
                                           a * sn * sn - 2.0 * b * sn * cs + c * cs * cs, inertia(2, 2)};
  return result;
}

}  // namespace agarre::sim
