// Putting carried grasp points back on a contour (thesis §5.3.3): the line through the two
// points is intersected with the object's contours and the intersections closest to each point
// are taken, so that the translated grasp points always lie on the object.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/vision/object_description.hpp"

namespace agarre::tracking {

// Where a line crosses an object's contour.
struct ContourCrossing {
  vision::LocationCoord location;  // the end of the crossed segment nearest to the crossing
  cv::Point2d point;               // the crossing itself, between two contour points
};

// Appends every crossing of the line through `origin` along `direction` with the object's
// contours to `out` (a line through a contour point counts once).
void line_crossings(const vision::ObjectDescription& object, cv::Point2d origin, cv::Point2d direction,
                    std::vector<ContourCrossing>& out);

// The contour points (location coordinates) of the intersections of line p1 p2 with every
// contour nearest to p1 and to p2 (two distinct intersections). With fewer than two
// intersections (the line misses the object), the contour points nearest to p1 and p2. nullopt
// when p1 == p2, the object has no points, or both would be the same point.
std::optional<std::pair<vision::LocationCoord, vision::LocationCoord>> snap_grasp_line(
    const vision::ObjectDescription& object, cv::Point2d p1, cv::Point2d p2);

}  // namespace agarre::tracking
