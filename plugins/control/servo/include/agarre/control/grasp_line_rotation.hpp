// The rotation about the grasp line, which the two grasp points cannot observe (thesis §6.5.2
// with eq. 6.30: the 6-d.o.f. matrix of two points has rank 5), as a screw of the end effector,
// and the screws orthogonal to it, to which the 6-d.o.f. law with the grasp points alone is
// restricted.
#pragma once

#include <Eigen/Core>

#include "agarre/control/servo_dimensions.hpp"

namespace agarre::control {

// The unit screw (V, ω) of a rotation about the line through p1 and p2 (same frame as the
// points): ω along p2 - p1 and V = p1 x ω, the velocity of the frame's origin. Zero when the
// points coincide.
Twist rotation_about_line(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2);

// An orthonormal basis (6 x 5) of the screws orthogonal to the unit screw `direction`.
Eigen::Matrix<double, 6, 5> orthogonal_complement(const Twist& direction);

}  // namespace agarre::control
