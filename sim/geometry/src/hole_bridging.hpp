// Holes joined to the outer ring by bridges (two coincident edges), so that one ring bounds the
// material and ear clipping applies (Eberly, "Triangulation by ear clipping", §3).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agarre/sim/polygon.hpp"

namespace agarre::sim::detail {

// Indices into `points` (outer then holes, as Triangulation::points); the bridge ends appear
// twice. `shape` must be valid and normalised.
std::optional<std::vector<std::uint32_t>> bridge_holes(const PolygonWithHoles& shape,
                                                       const std::vector<Eigen::Vector2d>& points, std::string* error);

}  // namespace agarre::sim::detail
