// Exact-sign segment and point predicates on doubles, shared by the validation, the hole bridging
// and the ear clipping.
#pragma once

#include <Eigen/Core>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim::detail {

// Sign of the cross product (b - a) x (c - a): 1 left turn, -1 right turn, 0 collinear.
int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

// Whether the closed segments [p1, p2] and [q1, q2] share a point (touching counts).
bool segments_intersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                        const Eigen::Vector2d& q2);

// Even-odd point-in-ring test; points on the boundary give either answer.
bool inside_ring(const Ring& ring, const Eigen::Vector2d& p);

}  // namespace agarre::sim::detail
