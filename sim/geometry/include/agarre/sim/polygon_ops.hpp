// Measures and clean-up of planar shapes (thesis §1.2.1): signed area, orientation, bounding box,
// and the removal of repeated and collinear vertices that the decomposition and the meshes do
// not need.
#pragma once

#include <Eigen/Core>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim {

// Shoelace area: positive when counter-clockwise, negative when clockwise.
double signed_area(const Ring& ring);

// The material's area: |outer| minus the |holes|, whatever the rings' orientations.
double area(const PolygonWithHoles& shape);

// Outer ring counter-clockwise, holes clockwise (the convention of polygon.hpp).
void normalise_orientation(PolygonWithHoles& shape);

// Drops vertices closer than `tolerance_m` to the previous one, and vertices whose two edges are
// collinear within `tolerance_m` (distance from the vertex to the chord of its neighbours).
Ring remove_redundant_vertices(const Ring& ring, double tolerance_m = 1e-9);
PolygonWithHoles remove_redundant_vertices(const PolygonWithHoles& shape, double tolerance_m = 1e-9);

struct BoundingBox {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  Eigen::Vector2d size() const { return max - min; }
};
BoundingBox bounding_box(const Ring& ring);  // all zero for an empty ring

void translate(PolygonWithHoles& shape, const Eigen::Vector2d& offset_m);

// Convex hull, counter-clockwise, without collinear vertices (Andrew's monotone chain).
Ring convex_hull(const Ring& points);

// The smallest distance between two parallel lines enclosing the ring, over all directions: the
// narrowest opening a parallel-jaw gripper needs to close across the whole object.
double minimum_width(const Ring& ring);

// Cross product (b - a) x (c - b): > 0 when a, b, c turn left.
inline double turn(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d u = b - a;
  const Eigen::Vector2d v = c - b;
  return u.x() * v.y() - u.y() * v.x();
}

}  // namespace agarre::sim
