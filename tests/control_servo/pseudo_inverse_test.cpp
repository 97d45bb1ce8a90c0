// The thresholded pseudo-inverse (thesis eq. 6.21): its three cases where they exist, the
// Moore-Penrose conditions where 6.21 does not (rank-deficient matrices), and degenerate input.
#include <catch2/catch.hpp>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>

#include "agarre/control/pseudo_inverse.hpp"

using namespace agarre::control;

namespace {

StackedMatrix<6> random_matrix(int rows, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  StackedMatrix<6> m(rows, 6);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < 6; ++c) m(r, c) = u(rng);
  return m;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("a full-rank tall matrix: (L^t L)^-1 L^t (eq. 6.21, n > m)") {
  std::mt19937 rng(11);
  PseudoInverse<6> pinv;
  for (int trial = 0; trial < 20; ++trial) {
    const StackedMatrix<6> l = random_matrix(16, rng);
    const auto& r = pinv.compute(l);
    REQUIRE(r.rank == 6);
    const Eigen::MatrixXd expected = (l.transpose() * l).inverse() * l.transpose();
    CHECK(max_abs(r.pseudo_inverse - expected) < 1e-12);
  }
}

TEST_CASE("a square nonsingular matrix: L^-1 (eq. 6.21, n = m)") {
  std::mt19937 rng(12);
  PseudoInverse<6> pinv;
  const StackedMatrix<6> l = random_matrix(6, rng);
  const auto& r = pinv.compute(l);
  REQUIRE(r.rank == 6);
  const Eigen::Matrix<double, 6, 6> square = l;
  CHECK(max_abs(r.pseudo_inverse - square.inverse()) < 1e-11);
}

TEST_CASE("a rank-deficient matrix: the vanishing singular value is dropped, not divided by") {
  std::mt19937 rng(13);
  StackedMatrix<6> l = random_matrix(8, rng);
  l.col(5) = 0.3 * l.col(1) - 2.0 * l.col(4);  // rank 5
  PseudoInverse<6> pinv;
  const auto& r = pinv.compute(l);
  CHECK(r.rank == 5);
  CHECK(r.pseudo_inverse.allFinite());
  CHECK(r.singular_values(5) < 1e-12 * r.singular_values(0));
  const Eigen::MatrixXd a = l;
  const Eigen::MatrixXd ap = r.pseudo_inverse;
  // Moore-Penrose: A A+ A = A, A+ A A+ = A+, (A A+)^t = A A+, (A+ A)^t = A+ A.
  CHECK(max_abs(a * ap * a - a) < 1e-12);
  CHECK(max_abs(ap * a * ap - ap) < 1e-10);
  CHECK(max_abs((a * ap).transpose() - a * ap) < 1e-12);
  CHECK(max_abs((ap * a).transpose() - ap * a) < 1e-12);
  // The null space: L n = 0, n = (0, 0.3, 0, 0, -2, -1) normalised, up to sign.
  const Eigen::Matrix<double, 6, 1> n = r.null_space.col(0);
  CHECK((l * n).cwiseAbs().maxCoeff() < 1e-12);
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0.0, 0.3, 0.0, 0.0, -2.0, -1.0;
  CHECK(std::abs(n.dot(expected.normalized())) == Approx(1.0).margin(1e-12));
  CHECK(r.condition_number() > 1.0);
}

TEST_CASE("a relative threshold: a singular value just above it is kept, just below it dropped") {
  Eigen::Matrix<double, 8, 6> base = Eigen::Matrix<double, 8, 6>::Zero();
  for (int i = 0; i < 6; ++i) base(i, i) = 1.0;
  StackedMatrix<6> l = base;
  l(5, 5) = 2e-6;
  CHECK(PseudoInverse<6>(1e-6).compute(l).rank == 6);
  l(5, 5) = 0.5e-6;
  PseudoInverse<6> pinv(1e-6);  // the result lives in the object: keep it alive
  const auto& r = pinv.compute(l);
  CHECK(r.rank == 5);
  CHECK(r.pseudo_inverse(5, 5) == 0.0);
}

TEST_CASE("zero, empty and non-finite matrices give rank 0 and a zero pseudo-inverse") {
  PseudoInverse<4> pinv;
  const StackedMatrix<4> zero = StackedMatrix<4>::Zero(8, 4);
  CHECK(pinv.compute(zero).rank == 0);
  CHECK(pinv.result().pseudo_inverse.isZero());
  StackedMatrix<4> nan = StackedMatrix<4>::Ones(8, 4);
  nan(3, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(pinv.compute(nan).rank == 0);
  CHECK(pinv.result().pseudo_inverse.allFinite());
  CHECK(pinv.compute(StackedMatrix<4>(0, 4)).rank == 0);
  CHECK(pinv.result().condition_number() == 1.0);
}
