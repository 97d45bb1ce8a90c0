// Collision pieces with a piece budget and an error bound (issue 24; docs/sim.md, "Collision
// pieces"): an approximate convex decomposition of a polygon with holes for the physics, so that
// a silhouette with thin parts costs the physics about what a simple shape does. The rendered
// mesh and the mass properties keep the exact shape; only what Bullet collides changes.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim {

struct CollisionOptions {
  double tolerance_m = 0.0005;      // the contact-geometry error allowed at first
  double max_tolerance_m = 0.002;   // raised step by step (x sqrt 2) up to this while over the budget
  int max_pieces = 32;              // the piece budget
};

// Empty when valid: tolerance_m in [0, max_tolerance_m], max_tolerance_m <= 0.02 m, max_pieces >= 1.
std::string check_collision_options(const CollisionOptions& options);

struct CollisionPieces {
  std::vector<ConvexPiece> pieces;  // convex, counter-clockwise; they cover the shape and may overlap
  std::size_t exact_piece_count = 0;  // the exact decomposition's pieces (Hertel–Mehlhorn)
  // The Hausdorff distance between the boundary of the pieces' union and the shape's boundary,
  // measured (boundary_distance(), an upper bound); 0 for the exact decomposition.
  double error_m = 0.0;
  // The tolerance the pieces meet: 0 for the exact pieces, otherwise options.tolerance_m or the
  // raised one. error_m <= tolerance_m always.
  double tolerance_m = 0.0;
  bool within_budget = true;  // pieces.size() <= max_pieces
};

// `shape` valid and normalised, `exact_pieces` its exact convex decomposition
// (merge_into_convex_pieces of its triangulation). Within the budget, the exact pieces are kept.
// Otherwise, for each tolerance ε from options.tolerance_m up to max_tolerance_m:
//  1. the rings are simplified by Douglas–Peucker at ε/2 (simplify_for_collision: re-validated,
//     smaller or none when the topology would change), triangulated and merged by Hertel–Mehlhorn;
//  2. neighbouring pieces are merged greedily, the smallest error first, into the convex hull of
//     their union while that hull's boundary stays within ε of the true boundary (the material it
//     adds outside the outline, and the true boundary it swallows), until the budget is met;
//  3. the Hausdorff distance of the result's boundary to the true one is measured; where it is
//     over ε, the hulls there are split into their pieces again, which are then kept out of the
//     merging, and 2-3 are repeated (up to 12 times; then the unmerged pieces of step 1).
// The first ε that meets the budget wins (a smaller ε stops as soon as its first merging pass is
// over the budget); if none does, the fewest pieces found, in practice those at
// max_tolerance_m, with within_budget false.
CollisionPieces collision_pieces(const PolygonWithHoles& shape, const std::vector<ConvexPiece>& exact_pieces,
                                 const CollisionOptions& options = {});

}  // namespace agarre::sim
