// Convex decomposition of a polygon with holes (thesis §1.2.1: concave objects and holes become a
// compound of convex prisms in the physics): the triangulation's triangles merged by
// Hertel–Mehlhorn, at most four times the optimal number of pieces.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agarre/sim/polygon.hpp"
#include "agarre/sim/triangulation.hpp"

namespace agarre::sim {

// Removes each diagonal whose removal leaves both neighbouring pieces' union convex. The pieces
// are counter-clockwise, without collinear vertices, and cover the triangulation exactly.
std::vector<ConvexPiece> merge_into_convex_pieces(const Triangulation& triangulation);

// triangulate() then merge_into_convex_pieces(); same preconditions as triangulate().
std::optional<std::vector<ConvexPiece>> decompose_convex(const PolygonWithHoles& shape, std::string* error = nullptr);

}  // namespace agarre::sim
