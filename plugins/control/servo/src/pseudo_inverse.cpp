#include "agarre/control/pseudo_inverse.hpp"

#include <algorithm>
#include <cmath>

namespace agarre::control {

template <int Cols>
double PseudoInverseResult<Cols>::condition_number() const {
  if (rank == 0) return 1.0;
  return singular_values(0) / singular_values(rank - 1);
}

template <int Cols>
PseudoInverse<Cols>::PseudoInverse(double relative_threshold) : threshold_(relative_threshold) {}

template <int Cols>
const PseudoInverseResult<Cols>& PseudoInverse<Cols>::compute(const StackedMatrix<Cols>& matrix) {
  const Eigen::Index rows = matrix.rows();
  PseudoInverseResult<Cols>& r = result_;
  r.pseudo_inverse.setZero(Cols, rows);
  r.singular_values.setZero();
  r.rank = 0;
  r.null_space.setIdentity();
  if (rows == 0 || !matrix.allFinite()) return r;

  transposed_ = matrix.transpose();
  svd_.compute(transposed_, Eigen::ComputeFullU | Eigen::ComputeThinV);
  const auto& sv = svd_.singularValues();  // min(Cols, rows), decreasing
  const Eigen::Index count = sv.size();
  r.singular_values.head(count) = sv;
  if (!(sv(0) > 0.0) || !std::isfinite(sv(0))) return r;

  // L = V S U^t, so L^† = U S^† V^t; the dropped directions of U span L's null space.
  const double cut = threshold_ * sv(0);
  for (Eigen::Index i = 0; i < count; ++i) {
    if (sv(i) > cut) ++r.rank;
  }
  const auto& u = svd_.matrixU();
  const auto& v = svd_.matrixV();
  for (int i = 0; i < r.rank; ++i) {
    r.pseudo_inverse.noalias() += (u.col(i) / sv(i)) * v.col(i).transpose();
  }
  // Null space first: the columns of U beyond the rank.
  for (int i = r.rank, k = 0; i < Cols; ++i, ++k) r.null_space.col(k) = u.col(i);
  return r;
}

template struct PseudoInverseResult<4>;
template struct PseudoInverseResult<5>;
template struct PseudoInverseResult<6>;
template class PseudoInverse<4>;
template class PseudoInverse<5>;
template class PseudoInverse<6>;

}  // namespace agarre::control
