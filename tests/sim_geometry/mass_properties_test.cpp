// Mass, centre of mass and inertia of the extruded prism against closed forms
// (sim/geometry/mass_properties).
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>

#include "agarre/sim/mass_properties.hpp"
#include "shapes.hpp"

using namespace agarre::sim;
using namespace agarre::sim::test;

namespace {
void check_matrix(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected, double relative) {
  const double scale = expected.cwiseAbs().maxCoeff();
  INFO("actual\n" << actual << "\nexpected\n" << expected);
  CHECK((actual - expected).cwiseAbs().maxCoeff() <= relative * scale);
}
}  // namespace

TEST_CASE("rectangle: the box inertia") {
  const double w = 0.08, h = 0.03, t = 0.01, rho = 2700.0;
  const MassProperties m = prism_mass_properties({rectangle(w, h, 0.5, -0.2), {}}, t, rho);
  const double mass = rho * w * h * t;
  CHECK(m.mass_kg == Approx(mass));
  CHECK(m.volume_m3 == Approx(w * h * t));
  CHECK(m.centre_of_mass_m.isApprox(Eigen::Vector3d(0.5, -0.2, t / 2), 1e-12));
  const Eigen::Matrix3d expected =
      Eigen::Vector3d(mass * (h * h + t * t) / 12, mass * (w * w + t * t) / 12, mass * (w * w + h * h) / 12).asDiagonal();
  check_matrix(m.inertia_kg_m2, expected, 1e-9);
  CHECK(m.principal_moments_kg_m2(0) <= m.principal_moments_kg_m2(1));
  CHECK(m.principal_axes.determinant() == Approx(1.0));
}

TEST_CASE("disk: a 2000-gon is the solid cylinder") {
  const double r = 0.04, t = 0.005, rho = 1000.0;
  const MassProperties m = prism_mass_properties({regular_polygon(2000, r), {}}, t, rho);
  const double mass = rho * M_PI * r * r * t;
  CHECK(m.mass_kg == Approx(mass).epsilon(1e-5));
  const Eigen::Matrix3d expected =
      Eigen::Vector3d(mass * (3 * r * r + t * t) / 12, mass * (3 * r * r + t * t) / 12, mass * r * r / 2).asDiagonal();
  check_matrix(m.inertia_kg_m2, expected, 1e-5);
}

TEST_CASE("ring: the hole is subtracted") {
  const double R = 0.03, r = 0.02, t = 0.004, rho = 7800.0;
  const MassProperties m =
      prism_mass_properties({regular_polygon(2000, R), {clockwise(regular_polygon(2000, r))}}, t, rho);
  const double mass = rho * M_PI * (R * R - r * r) * t;
  CHECK(m.mass_kg == Approx(mass).epsilon(1e-5));
  CHECK(m.centre_of_mass_m.head<2>().norm() < 1e-12);
  const double s = R * R + r * r;
  const Eigen::Matrix3d expected =
      Eigen::Vector3d(mass * (3 * s + t * t) / 12, mass * (3 * s + t * t) / 12, mass * s / 2).asDiagonal();
  check_matrix(m.inertia_kg_m2, expected, 1e-5);
}

TEST_CASE("a hole's orientation does not matter") {
  const MassProperties cw = prism_mass_properties({rectangle(4, 4), {clockwise(rectangle(1, 1, 1, 1))}}, 1, 1);
  const MassProperties ccw = prism_mass_properties({rectangle(4, 4), {rectangle(1, 1, 1, 1)}}, 1, 1);
  CHECK(cw.mass_kg == Approx(15.0));
  CHECK(ccw.mass_kg == Approx(15.0));
  CHECK(cw.inertia_kg_m2.isApprox(ccw.inertia_kg_m2));
}

TEST_CASE("L-shape: two rectangles by the parallel-axis theorem, with the product of inertia") {
  const double w = 0.06, a = 0.015, t = 0.003, rho = 7800.0;
  const MassProperties m = prism_mass_properties({l_shape(w, a), {}}, t, rho);
  // Bottom bar w x a at (w/2, a/2); left bar a x (w - a) at (a/2, a + (w - a)/2).
  struct Box {
    double width, height, x, y;
  };
  const Box boxes[2] = {{w, a, w / 2, a / 2}, {a, w - a, a / 2, a + (w - a) / 2}};
  double mass = 0, cx = 0, cy = 0;
  for (const Box& b : boxes) {
    const double mb = rho * b.width * b.height * t;
    mass += mb, cx += mb * b.x, cy += mb * b.y;
  }
  cx /= mass, cy /= mass;
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  for (const Box& b : boxes) {
    const double mb = rho * b.width * b.height * t;
    const double dx = b.x - cx, dy = b.y - cy;
    expected(0, 0) += mb * (b.height * b.height + t * t) / 12 + mb * dy * dy;
    expected(1, 1) += mb * (b.width * b.width + t * t) / 12 + mb * dx * dx;
    expected(2, 2) += mb * (b.width * b.width + b.height * b.height) / 12 + mb * (dx * dx + dy * dy);
    expected(0, 1) -= mb * dx * dy;
  }
  expected(1, 0) = expected(0, 1);
  CHECK(m.mass_kg == Approx(mass));
  CHECK(m.centre_of_mass_m.isApprox(Eigen::Vector3d(cx, cy, t / 2), 1e-12));
  CHECK(expected(0, 1) != 0.0);
  check_matrix(m.inertia_kg_m2, expected, 1e-9);
  // The principal decomposition reproduces the tensor.
  const Eigen::Matrix3d back =
      m.principal_axes * m.principal_moments_kg_m2.asDiagonal() * m.principal_axes.transpose();
  check_matrix(back, m.inertia_kg_m2, 1e-9);
  // So does the z-up principal frame: a turn about z diagonalises the tensor.
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(m.principal_angle_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  check_matrix(rz.transpose() * m.inertia_kg_m2 * rz, m.planar_principal_moments_kg_m2.asDiagonal(), 1e-9);
  // By symmetry about the line y = x, the principal axes of the L are at ±45°.
  CHECK(std::abs(std::abs(m.principal_angle_rad) - M_PI / 4) < 1e-9);
}
