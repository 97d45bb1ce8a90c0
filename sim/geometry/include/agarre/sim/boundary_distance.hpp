// The contact-geometry error of collision pieces (issue 24; docs/sim.md, "Collision pieces"):
// the Hausdorff distance between the boundary of the pieces' union and the true boundary of the
// shape (outline and holes), measured both ways.
#pragma once

#include <vector>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim {

struct BoundaryDistance {
  double pieces_to_shape_m = 0.0;  // the farthest point of the union's boundary from the shape's boundary
  double shape_to_pieces_m = 0.0;  // the farthest point of the shape's boundary from the union's boundary
  double hausdorff_m = 0.0;        // the larger of the two
};

// Both directed distances, from points every `spacing_m` (at least) along each boundary, plus
// spacing_m / 2: distances are 1-Lipschitz along a boundary, so each value is an upper bound
// within spacing_m / 2 of the exact one. The union's boundary is computed exactly (each piece's
// edges clipped by the other pieces; edges shared by two pieces are inside the union). The
// pieces must be convex and counter-clockwise; they may overlap.
// When `far_points` is given, it receives the sample points (of either boundary) farther than
// `beyond_m` from the other boundary.
BoundaryDistance boundary_distance(const PolygonWithHoles& shape, const std::vector<ConvexPiece>& pieces, double spacing_m,
                                   double beyond_m = 0.0, std::vector<Eigen::Vector2d>* far_points = nullptr);

}  // namespace agarre::sim
