// Planar shapes of the simulated objects (thesis §1.2.1: an object is "the extrusion of its
// projected silhouette"): a simple outer boundary with simple holes, in metres, in the object's
// own frame (x, y on the table plane).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace agarre::sim {

using Ring = std::vector<Eigen::Vector2d>;  // a closed simple polygon; the last vertex is not repeated

struct PolygonWithHoles {
  Ring outer;               // counter-clockwise
  std::vector<Ring> holes;  // clockwise, each strictly inside `outer`, disjoint from the others
};

// A convex polygon, counter-clockwise, no three consecutive vertices collinear.
struct ConvexPiece {
  Ring vertices;
};

}  // namespace agarre::sim
