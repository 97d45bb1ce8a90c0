// The pseudo-inverse L_s^† of eq. 6.21, computed from the singular value decomposition with a
// threshold, so that a vanishing singular value is dropped instead of divided by: with the
// two grasp points alone the 6-d.o.f. matrix has rank 5 (rotation about the grasp line is not
// observable), and 6.21's (L^t L)^-1 does not exist.
#pragma once

#include <Eigen/SVD>

#include "agarre/control/servo_dimensions.hpp"

namespace agarre::control {

// Singular values s_i with s_i <= threshold * s_max count as zero (ViSP's vpMatrix::pseudoInverse
// rule; its default threshold is 1e-6). A matrix whose largest singular value is 0 (or not
// finite) has rank 0 and a zero pseudo-inverse.
template <int Cols>
struct PseudoInverseResult {
  PseudoInverseMatrix<Cols> pseudo_inverse;   // Cols x rows
  Eigen::Matrix<double, Cols, 1> singular_values = Eigen::Matrix<double, Cols, 1>::Zero();  // decreasing
  int rank = 0;
  // Orthonormal basis of the null space of L (the unobservable screws): its first
  // Cols - rank columns. Meaningful only when rank < Cols.
  Eigen::Matrix<double, Cols, Cols> null_space = Eigen::Matrix<double, Cols, Cols>::Zero();
  // s_max / s_min of the kept singular values (1 when rank is 0).
  double condition_number() const;
};

// Holds the SVD's work space, so that computing a pseudo-inverse allocates nothing.
template <int Cols>
class PseudoInverse final {
 public:
  explicit PseudoInverse(double relative_threshold = 1e-6);
  // `matrix` must have at least one row and at most kMaxFeatureRows.
  const PseudoInverseResult<Cols>& compute(const StackedMatrix<Cols>& matrix);
  const PseudoInverseResult<Cols>& result() const { return result_; }
  double relative_threshold() const { return threshold_; }

 private:
  double threshold_;
  // SVD of L^t (Cols x rows): its full U (Cols x Cols) is L's V, its thin V is L's thin U,
  // which Eigen offers only for a dynamic number of columns.
  Eigen::JacobiSVD<PseudoInverseMatrix<Cols>> svd_;
  PseudoInverseMatrix<Cols> transposed_;
  PseudoInverseResult<Cols> result_;
};

extern template class PseudoInverse<4>;
extern template class PseudoInverse<5>;
extern template class PseudoInverse<6>;

}  // namespace agarre::control
