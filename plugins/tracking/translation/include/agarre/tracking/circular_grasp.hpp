// Grasps on circular objects (a disk, a washer, a ring). A circle's contour does not show its
// turn: every translation carries a grasp on it with no rotation while the camera turns, so a
// 4-d.o.f. law chasing the grasp line's angle never converges. Every diameter is as good a grasp,
// so the tracker may hold the grasp along a chosen image direction (the fingers' line at the
// target) instead, and the law has no turn to make. A departure from thesis §5.4 (docs/tracking.md).
#pragma once

#include <optional>

#include "agarre/grasp/grasp_description.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::tracking {

// Largest deviation of the external contour's distance to the centroid, as a fraction of its
// mean, for which an object counts as circular (a rendered 40 px disk deviates by about 2 %).
inline constexpr double kCircularTolerance = 0.05;

// Whether every point of the object's external contour lies within `tolerance` (a fraction of the
// mean) of the mean distance to the silhouette's centroid.
bool is_circular(const vision::ObjectDescription& object, double tolerance = kCircularTolerance);

// `grasp` turned about its object's centroid onto the diameter along `angle_rad` (from +u towards
// +v), its points put on the contour, point 1 on the side of the old point 1. nullopt when the
// line gives no two contour points.
std::optional<grasp::GraspDescription> diameter_grasp(const grasp::GraspDescription& grasp, double angle_rad);

}  // namespace agarre::tracking
