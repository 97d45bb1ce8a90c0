// The grasp points of one stereo image carried to the other by the disparity of the object's
// centroid (a flat object facing the head, as in the thesis's set-up, shifts between the two
// images as a whole), each put on the nearest contour point of the same edge. No calibration is
// used: the shift is measured on the two silhouettes, so a rough calibration does not move the
// points off their true rows. A translation that resolves the turn of a symmetric object (a
// disk, a square) differently in the two images, or fails on a thin one, is checked against it.
#pragma once

#include <optional>
#include <utility>

#include <opencv2/core/types.hpp>

#include "agarre/grasp/grasp_description.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::tracking {

// The contour points of `other` nearest to the reference grasp's points shifted by the centroids'
// disparity, each on an edge that runs the way the reference point's does (tangents within about
// 45°: a thin part's other side, a few pixels away, is never taken). nullopt when no such point is
// within max_shift_px of its shifted point, or both would be the same contour point.
std::optional<std::pair<vision::LocationCoord, vision::LocationCoord>> disparity_locations(
    const grasp::GraspDescription& reference, const vision::ObjectDescription& other, double max_shift_px);

}  // namespace agarre::tracking
