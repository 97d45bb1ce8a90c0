// Checks that a shape can be decomposed, meshed and weighed (thesis §1.2.1): every problem is a
// sentence naming the ring and the vertex, so a user can fix the object file.
#pragma once

#include <string>
#include <vector>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim {

// Empty when the shape is valid: outer and every hole have at least 3 vertices, finite
// coordinates, no edge shorter than `min_edge_m`, no self-intersection, holes strictly inside the
// outer ring and disjoint from each other (no shared point), non-zero area. Orientation is not
// checked: normalise_orientation() fixes it.
std::vector<std::string> validate(const PolygonWithHoles& shape, double min_edge_m = 1e-7);

}  // namespace agarre::sim
