// The object-centred frame of the relative grasp description (thesis §5.2.5, §5.3.2): the
// silhouette's centroid and its minimum-inertia axis, with the axis's sign made definite.
#pragma once

#include <opencv2/core/types.hpp>

#include "agarre/vision/object_description.hpp"

namespace agarre::grasp {

struct ObjectFrame {
  cv::Point2d centroid;                // of the silhouette (its moments), px
  cv::Point2d min_axis{1.0, 0.0};      // Imin, unit, oriented (see object_frame())
  cv::Point2d max_axis{0.0, 1.0};      // Imax: Imin turned +90 deg (clockwise on the screen)
  double scale_px = 1.0;               // sqrt(area): the length unit of relative distances
  // True when the orientation of Imin came from the skewness; false when the shape is
  // (nearly) symmetric along it or its axes are undefined (a disk): then the perception
  // library's axis, angle in (-90, 90] deg, is used as is.
  bool oriented_by_skewness = false;
};

// The second-order moments give the axis up to its sign. The sign is chosen so that the third
// central moment of the silhouette along the axis, integral of ((p - c) . Imin)^3 over the
// region (computed from the contours with Green's theorem, holes subtracted), is positive:
// Imin points towards the side the mass is skewed to (the long tail). When |skewness| (that
// moment over area * sigma^3) is below `min_skewness`, the sign is left as the perception
// library gives it. Preconditions: !object.contours.empty(), object.moments.area_px2 > 0.
ObjectFrame object_frame(const vision::ObjectDescription& object, double min_skewness = 0.01);

// Third central moment along a unit direction, px^5 (exposed for tests).
double third_moment_along(const vision::ObjectDescription& object, cv::Point2d centroid, cv::Point2d direction);

}  // namespace agarre::grasp
