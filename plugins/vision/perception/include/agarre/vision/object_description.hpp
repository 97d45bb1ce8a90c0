// The generic object description (thesis §4.2.4, §4.5): an object is its external contour
// and the contours of its holes, with the silhouette's moments; and the list of the objects
// found in one image.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/vision/contour.hpp"
#include "agarre/vision/silhouette_moments.hpp"

namespace agarre::vision {

// Location coordinates (C, P): contour C of the object, point P of its complete list.
struct LocationCoord {
  int contour = 0;  // C
  int point = 0;    // P
  bool operator==(const LocationCoord&) const = default;
};

// RRP coordinates (C, Ref, Interp): contour C, reference point Ref, Interp points after it.
struct RrpCoord {
  int contour = 0;  // C
  int ref = 0;      // Ref
  int interp = 0;   // Interp
  bool operator==(const RrpCoord&) const = default;
};

// Plain values (vectors of points, no pointers), so that a description can be copy-assigned
// into a reused one without allocating when the sizes repeat.
struct ObjectDescription {
  std::vector<Contour> contours;  // [0] the external contour, then the holes (internal)
  SilhouetteMoments moments;      // of the silhouette: the external region minus the holes
  cv::Rect bounding_box;          // of the silhouette's pixels, full-image coordinates
  bool touches_border = false;    // cut by the edge of the image or of the searched window:
                                  // the object is not fully observable

  // Preconditions: !contours.empty() (every extracted object has its external contour).
  const Contour& external() const { return contours.front(); }
  std::span<const Contour> holes() const { return std::span<const Contour>(contours).subspan(1); }
};

// The objects found in one image, in raster order of the first pixel of their external
// contours (top row first, then leftmost).
struct ObjectList {
  std::vector<ObjectDescription> objects;
  cv::Size image_size;  // of the full image
  cv::Rect region;      // the part that was searched (the region of interest), full-image px
};

// Conversions between the two indexings; nullopt when the coordinates name no point.
std::optional<RrpCoord> to_rrp(const ObjectDescription& object, LocationCoord location);
std::optional<LocationCoord> to_location(const ObjectDescription& object, RrpCoord rrp);
// The (u, v) of a point given by its location coordinates; nullopt when there is none.
std::optional<cv::Point2d> point_at(const ObjectDescription& object, LocationCoord location);

}  // namespace agarre::vision
