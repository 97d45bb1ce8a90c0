// Object selection (thesis §4.2.3): one object out of those found in an image, by size or
// by the distance of its centroid to a reference point.
#pragma once

#include <cstddef>
#include <optional>

#include <opencv2/core/types.hpp>

#include "agarre/vision/object_description.hpp"

namespace agarre::vision {

enum class SelectionCriterion {
  largest,   // greatest silhouette area
  smallest,  // least silhouette area
  closest,   // centroid closest to the reference point
  farthest,  // centroid farthest from the reference point
};

struct SelectionParams {
  SelectionCriterion criterion = SelectionCriterion::largest;
  // Leave out objects cut by the border of the image or window (not fully observable).
  bool exclude_touching_border = false;
};

// The centre of an image in the pixel-centre convention of contour.hpp: ((w-1)/2, (h-1)/2).
cv::Point2d image_centre(cv::Size size);

// The index of the selected object in objects.objects, or nullopt when no object qualifies.
// The reference point (for closest and farthest) defaults to the centre of the full image,
// as in the thesis; give the previous centroid, or the other camera's, to follow an object.
// Ties go to the object that comes first in the list.
std::optional<std::size_t> select_object(const ObjectList& objects, const SelectionParams& params,
                                         std::optional<cv::Point2d> reference = std::nullopt);

}  // namespace agarre::vision
