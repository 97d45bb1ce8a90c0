// The rendered object (thesis §1.2.1, "the extrusion of its projected silhouette"): the shape
// extruded from z = 0 to z = thickness as a closed triangle mesh with flat normals.
#pragma once

#include <optional>
#include <string>

#include "agarre/sim/mesh.hpp"
#include "agarre/sim/polygon.hpp"
#include "agarre/sim/triangulation.hpp"

namespace agarre::sim {

// Bottom cap (normal -z), top cap (+z) from `triangulation` (of `shape`), one quad per edge of
// every ring with its outward normal (into the hole for holes); vertices are duplicated at every
// crease so each face is flat-shaded. Triangles are counter-clockwise seen from outside.
TriangleMesh extrude(const PolygonWithHoles& shape, const Triangulation& triangulation, double thickness_m);

// Triangulates first (same preconditions as triangulate()).
std::optional<TriangleMesh> extrude(const PolygonWithHoles& shape, double thickness_m, std::string* error = nullptr);

}  // namespace agarre::sim
