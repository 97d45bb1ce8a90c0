// Test shapes with known answers, and the checks every triangulation and decomposition must pass.
#pragma once

#include <vector>

#include "agarre/sim/polygon.hpp"
#include "agarre/sim/triangulation.hpp"

namespace agarre::sim::test {

Ring rectangle(double width, double height, double cx = 0.0, double cy = 0.0);
Ring regular_polygon(int sides, double radius, double cx = 0.0, double cy = 0.0);  // CCW
Ring star(int points, double outer_radius, double inner_radius);
Ring clockwise(Ring ring);

// An L: a w x w square minus its upper-right (w - a) x (w - a) corner (arm width a).
Ring l_shape(double w, double a);
// A comb: `teeth` teeth of width 1 and gaps of width 1, height 3, on a base of height 1.
Ring comb(int teeth);
// A plate with a grid of nx x ny square holes.
PolygonWithHoles perforated_plate(int nx, int ny);

// Whether `p` is inside the material (inside outer, outside every hole).
bool in_material(const PolygonWithHoles& shape, const Eigen::Vector2d& p);

// Every triangle counter-clockwise with positive area, its centroid in the material, and the
// areas adding up to the shape's area (relative tolerance).
void check_triangulation(const PolygonWithHoles& shape, const Triangulation& triangulation);

}  // namespace agarre::sim::test
