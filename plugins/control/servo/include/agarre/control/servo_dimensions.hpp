// Sizes and matrix types of the control law (thesis §6.5): how many feature points it takes,
// and fixed-capacity Eigen types so that a control-law step never allocates.
#pragma once

#include <Eigen/Core>

namespace agarre::control {

// The controlled degrees of freedom of the end effector (§6.3.3).
enum class DofMode {
  four,  // ṙ = (Vx, Vy, Vz, ωz), eq. 6.5: the image planes stay parallel to the object plane
  six,   // ṙ6 = (Vx, Vy, Vz, ωx, ωy, ωz), eq. 6.6
};
inline constexpr int dof_count(DofMode mode) { return mode == DofMode::four ? 4 : 6; }
const char* to_string(DofMode mode);

// Feature points: the two grasp points of eq. 6.1 first, then up to six extra points of the
// object (for instance contour points tracked by the homography, §5.3.3) that make rotations
// about the grasp line observable in the 6-d.o.f. law.
inline constexpr int kGraspPointCount = 2;
inline constexpr int kMaxFeaturePoints = 8;
inline constexpr int kMaxExtraPoints = kMaxFeaturePoints - kGraspPointCount;
// s stacks (x, y) of every point in the left image, then in the right one (eq. 6.1).
inline constexpr int kMaxFeatureRows = 2 * 2 * kMaxFeaturePoints;

// A velocity screw of the end effector, (V, ω) in its own frame: (Vx, Vy, Vz, ωx, ωy, ωz).
using Twist = Eigen::Matrix<double, 6, 1>;
// The 6x6 transform of a velocity screw from one frame to another (eq. 6.31).
using TwistTransform = Eigen::Matrix<double, 6, 6>;

// Stacked features and matrices, with a capacity of kMaxFeatureRows rows.
using FeatureVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFeatureRows, 1>;
template <int Cols>
using StackedMatrix = Eigen::Matrix<double, Eigen::Dynamic, Cols, 0, kMaxFeatureRows, Cols>;
template <int Cols>
using PseudoInverseMatrix = Eigen::Matrix<double, Cols, Eigen::Dynamic, 0, Cols, kMaxFeatureRows>;

}  // namespace agarre::control
