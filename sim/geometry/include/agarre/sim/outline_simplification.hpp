// Douglas–Peucker simplification of a polygon with holes for the collision shape only (issue 24;
// docs/sim.md, "Collision pieces"): fewer vertices, fewer convex pieces, the same topology. The
// rendered outline and the mass properties keep the exact shape.
#pragma once

#include "agarre/sim/polygon.hpp"

namespace agarre::sim {

// The closed ring with the vertices Douglas–Peucker keeps at `tolerance_m` (distance to the
// chord *segment*, so the ring and its simplification are within tolerance_m of each other both
// ways); at least 3 vertices, in the ring's order. The result may cross itself: see below.
Ring simplify_ring(const Ring& ring, double tolerance_m);

// Each ring simplified at `tolerance_m`, or at half of it, a quarter, ... (up to 6 halvings, then
// exact) while that ring would cross itself or turn over; then, while the rings together are not
// a valid shape of the same topology (a hole crossing the outline or another hole), every ring's
// tolerance is capped at half as much, and last the exact shape is returned. `used_tolerance_m`
// (optional) receives the largest tolerance used, 0 for the exact shape. `shape` must be valid and
// normalised (validate(), normalise_orientation()).
PolygonWithHoles simplify_for_collision(const PolygonWithHoles& shape, double tolerance_m, double* used_tolerance_m = nullptr);

}  // namespace agarre::sim
