// RPY convention of eq. 4.2 and the rigid transform of eq. 4.1.
#include "agarre/vision/rigid_transform.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

using namespace agarre::vision;

namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-12) {
  return (a - b).cwiseAbs().maxCoeff() <= tol;
}

const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

}  // namespace

TEST_CASE("elementary rotations are right-handed", "[rpy]") {
  CHECK(near(rotation_x(kHalfPi) * kY, kZ));
  CHECK(near(rotation_x(kHalfPi) * kZ, -kY));
  CHECK(near(rotation_y(kHalfPi) * kZ, kX));
  CHECK(near(rotation_y(kHalfPi) * kX, -kZ));
  CHECK(near(rotation_z(kHalfPi) * kX, kY));
  CHECK(near(rotation_z(kHalfPi) * kY, -kX));
  // Each leaves its own axis alone.
  CHECK(near(rotation_x(0.7) * kX, kX));
  CHECK(near(rotation_y(0.7) * kY, kY));
  CHECK(near(rotation_z(0.7) * kZ, kZ));
}

TEST_CASE("RPY applies gamma about X first, then beta about Y, then alpha about Z (eq. 4.2)", "[rpy]") {
  // Only gamma: a rotation about X.
  CHECK(near(rotation_rpy({0, 0, kHalfPi}) * kY, kZ));
  // Only beta: about Y.
  CHECK(near(rotation_rpy({0, kHalfPi, 0}) * kZ, kX));
  // Only alpha: about Z.
  CHECK(near(rotation_rpy({kHalfPi, 0, 0}) * kX, kY));

  // gamma = alpha = pi/2: Rx takes Y to Z, then Rz leaves Z alone -> Z.
  // The other order (Rx Rz) would take Y to -X and then leave it: -X.
  CHECK(near(rotation_rpy({kHalfPi, 0, kHalfPi}) * kY, kZ));
  CHECK(near(rotation_x(kHalfPi) * rotation_z(kHalfPi) * kY, -kX));

  // gamma = beta = pi/2: Rx takes Y to Z, Ry takes Z to X -> X.
  CHECK(near(rotation_rpy({0, kHalfPi, kHalfPi}) * kY, kX));
  // alpha = beta = pi/2: Ry takes X to -Z, Rz leaves it -> -Z; and Z -> X -> Y.
  CHECK(near(rotation_rpy({kHalfPi, kHalfPi, 0}) * kX, -kZ));
  CHECK(near(rotation_rpy({kHalfPi, kHalfPi, 0}) * kZ, kY));

  // The product matches Rz(a) Ry(b) Rx(g) for arbitrary angles.
  const RpyAngles a{0.3, -0.4, 1.1};
  CHECK((rotation_rpy(a) - rotation_z(0.3) * rotation_y(-0.4) * rotation_x(1.1)).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("RPY angles are recovered from the rotation", "[rpy]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-std::numbers::pi + 1e-9, std::numbers::pi);
  std::uniform_real_distribution<double> pitch(-kHalfPi + 1e-6, kHalfPi - 1e-6);
  for (int i = 0; i < 1000; ++i) {
    const RpyAngles in{any(rng), pitch(rng), any(rng)};
    const RpyAngles out = rpy_from_rotation(rotation_rpy(in));
    REQUIRE(out.alpha_rad == Approx(in.alpha_rad).margin(1e-9));
    REQUIRE(out.beta_rad == Approx(in.beta_rad).margin(1e-9));
    REQUIRE(out.gamma_rad == Approx(in.gamma_rad).margin(1e-9));
  }
}

TEST_CASE("at gimbal lock the recovered angles give the same rotation", "[rpy]") {
  for (double beta : {kHalfPi, -kHalfPi}) {
    const RpyAngles in{0.4, beta, -0.9};
    const RpyAngles out = rpy_from_rotation(rotation_rpy(in));
    CHECK(out.beta_rad == Approx(beta));
    CHECK(out.gamma_rad == 0.0);
    CHECK((rotation_rpy(out) - rotation_rpy(in)).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("a rigid transform maps P_from to P_to = R P_from + t, as a 4x4 matrix of eq. 4.1", "[transform]") {
  const RigidTransform t = RigidTransform::from_rpy({1, 2, 3}, {kHalfPi, 0, 0});
  // R = Rz(pi/2): (1, 0, 0) -> (0, 1, 0); plus t.
  CHECK(near(t.apply({1, 0, 0}), {1, 3, 3}));
  CHECK(near(t * Eigen::Vector3d(1, 0, 0), {1, 3, 3}));
  const Eigen::Matrix4d m = t.matrix();
  CHECK(m.row(3) == Eigen::RowVector4d(0, 0, 0, 1));
  CHECK(m.topRightCorner<3, 1>() == Eigen::Vector3d(1, 2, 3));
  CHECK(m.topLeftCorner<3, 3>() == rotation_z(kHalfPi));
  const Eigen::Vector4d homogeneous = m * Eigen::Vector4d(1, 0, 0, 1);
  CHECK(near(homogeneous.head<3>(), {1, 3, 3}));
}

TEST_CASE("composition, inverse and the 4x4 form agree", "[transform]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  auto random_transform = [&] { return RigidTransform::from_rpy({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}); };
  for (int i = 0; i < 200; ++i) {
    const RigidTransform a = random_transform(), b = random_transform();
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    REQUIRE(near((a * b).apply(p), a.apply(b.apply(p)), 1e-12));
    REQUIRE(near(a.inverse().apply(a.apply(p)), p, 1e-12));
    REQUIRE((a * a.inverse()).is_approx(RigidTransform(), 1e-12));
    REQUIRE(((a * b).matrix() - a.matrix() * b.matrix()).cwiseAbs().maxCoeff() < 1e-12);
    REQUIRE((a.inverse().matrix() - a.matrix().inverse()).cwiseAbs().maxCoeff() < 1e-12);
    const auto back = RigidTransform::from_matrix(a.matrix());
    REQUIRE(back);
    REQUIRE(back->is_approx(a, 0.0));
    REQUIRE(RigidTransform::from_rpy(a.translation_m(), a.rpy()).is_approx(a, 1e-12));
  }
}

TEST_CASE("a matrix that is not rigid is refused with the reason", "[transform]") {
  std::string why;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m(0, 0) = -1;  // a mirror
  CHECK_FALSE(RigidTransform::from_matrix(m, &why));
  CHECK(why == "it is a reflection (determinant -1)");

  m = Eigen::Matrix4d::Identity();
  m(0, 1) = 0.5;
  CHECK_FALSE(RigidTransform::from_matrix(m, &why));
  CHECK(why == "it is not orthonormal (|R^t R - I| = 0.5)");

  m = Eigen::Matrix4d::Identity();
  m(3, 3) = 2;
  CHECK_FALSE(RigidTransform::from_matrix(m, &why));
  CHECK(why == "its last row is (0 0 0 2), expected (0 0 0 1)");

  m = Eigen::Matrix4d::Identity();
  m(1, 3) = std::nan("");
  CHECK_FALSE(RigidTransform::from_matrix(m, &why));
  CHECK(why == "it has non-finite entries");
}

TEST_CASE("the rotation angle of a transform", "[transform]") {
  CHECK(RigidTransform().rotation_angle_rad() == 0.0);
  CHECK(RigidTransform::from_rpy({0, 0, 0}, {0.25, 0, 0}).rotation_angle_rad() == Approx(0.25));
  CHECK(RigidTransform::from_rpy({0, 0, 0}, {0, -0.5, 0}).rotation_angle_rad() == Approx(0.5));
}
