// The point of an object that faces a grasp region across the object (a departure from thesis
// §5.2.7, docs/grasp-search.md "Corner contacts"). A flat fingertip closing along a region's
// inward normal meets the object first at its external contour's point farthest along that
// normal: a corner, or the top of a rounded end. The fingertip's face then pushes along the grasp
// line whatever the contour's direction there, so the pair is a squeezing grasp when the line
// from that point along the normal meets the region. A triangle, which has no two opposed sides,
// is grasped this way: a side against the opposite corner.
#pragma once

#include <optional>

#include "agarre/grasp/grasp_regions.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp {

// P (on the external contour) of the point facing `region`, or nullopt when the region is on a
// hole, the point is on the region itself, or the line from it along the region's normal passes
// beside the region. Among points equally far (a side parallel to the region), the one nearest
// to the centroid's line along the normal.
std::optional<int> facing_point(const vision::ObjectDescription& object, const GraspRegion& region);

}  // namespace agarre::grasp
