// Pixel-exact moments of a silhouette from its contours, by the delta rule (thesis §5.2.5,
// [204], extended to holes in [173]): the silhouette is a set of row runs, and every run
// starts and ends at a contour pixel with background on its left or right.
#pragma once

#include <span>

#include <opencv2/core/types.hpp>

namespace agarre::vision::detail {

// Raw moments sum over pixels of u^p v^q, in coordinates relative to an origin.
struct RawMoments {
  double m00 = 0.0;
  double m10 = 0.0;
  double m01 = 0.0;
  double m20 = 0.0;
  double m11 = 0.0;
  double m02 = 0.0;
};

// Adds one contour's run ends to `sums`. The contour is a chain of 8-connected pixel centres
// from cv::findContours, oriented clockwise on the screen (positive signed area): an external
// contour has the background on its left, a hole (`internal`) on its right. Summing over an
// object's external contour and some of its holes gives the moments of the external region
// minus those holes (holes left out count as object).
//
// Precondition: the contour has a non-zero signed area, or a single point. A zero-area chain
// (an object one pixel wide everywhere) has no orientation to tell its sides apart.
void add_run_ends(std::span<const cv::Point> contour, bool internal, cv::Point origin, RawMoments& sums);

}  // namespace agarre::vision::detail
