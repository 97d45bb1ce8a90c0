// Area, centroid, second-order central moments and inertia axes of an object's silhouette,
// holes subtracted (thesis §5.2.5: the object-centred frame of the grasp description).
#pragma once

#include <opencv2/core/types.hpp>

namespace agarre::vision {

// Moments of the set of silhouette pixels, each pixel counted at its centre (the discrete
// moments cv::moments gives for a binary image): m00 is the pixel count and, for instance,
// mu20 = sum over the pixels of (u - u_c)^2. Coordinates in full-image pixels.
struct SilhouetteMoments {
  double area_px2 = 0.0;        // m00: number of pixels
  cv::Point2d centroid;         // (u_c, v_c) = (m10 / m00, m01 / m00)
  double mu20 = 0.0;            // central moments, in px^4 (px^2 per pixel, summed)
  double mu11 = 0.0;
  double mu02 = 0.0;
  double inertia_min = 0.0;     // principal moments: inertia about the minimum- and the
  double inertia_max = 0.0;     // maximum-inertia axis (eigenvalues of [mu20 mu11; mu11 mu02])
  // Angle of the minimum-inertia axis (the major axis of the best-fit ellipse) from +u
  // towards +v, i.e. clockwise on the screen, in (-pi/2, pi/2].
  double min_inertia_angle_rad = 0.0;
  cv::Point2d min_inertia_axis{1.0, 0.0};  // (cos a, sin a)
  cv::Point2d max_inertia_axis{0.0, 1.0};  // (-sin a, cos a): the minimum axis turned +90 deg
  // False when the inertia is the same about every axis (a disk, a square, any regular
  // polygon): the axes are then arbitrary and the angle is 0 by convention.
  bool axes_defined = false;
};

// From the pixel count, the centroid and the central moments (computes the principal axes).
SilhouetteMoments silhouette_moments(double area_px2, cv::Point2d centroid, double mu20, double mu11, double mu02);

// From OpenCV's moments of a mask whose pixel (0, 0) lies at `origin` in the full image.
SilhouetteMoments silhouette_moments(const cv::Moments& moments, cv::Point2d origin);

// Of the non-zero pixels of an 8-bit mask whose pixel (0, 0) lies at `origin`.
SilhouetteMoments silhouette_moments(const cv::Mat& mask, cv::Point2d origin = {});

}  // namespace agarre::vision
