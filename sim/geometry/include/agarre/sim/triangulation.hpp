// Triangulation of a polygon with holes, by ear clipping after the holes are bridged into the
// outer ring: the caps of the extruded object (thesis §1.2.1) and the input of the convex
// decomposition.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim {

struct Triangulation {
  // The shape's vertices: the outer ring's, then each hole's in order (no new vertex is added).
  std::vector<Eigen::Vector2d> points;
  // Counter-clockwise triangles, indices into `points`; their areas add up to area(shape).
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// The index of the first vertex of each ring in Triangulation::points: outer at 0, hole k at
// ring_offsets[k + 1]; the last entry is the total count.
std::vector<std::uint32_t> ring_offsets(const PolygonWithHoles& shape);

// `shape` must be valid (validate()) and normalised (outer CCW, holes CW); collinear vertices are
// allowed. Returns nothing, with a sentence in *error, when ear clipping gets stuck (a shape that
// is invalid after all).
std::optional<Triangulation> triangulate(const PolygonWithHoles& shape, std::string* error = nullptr);

}  // namespace agarre::sim
