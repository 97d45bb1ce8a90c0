// Test shapes for the B-spline library: reference splines, their silhouettes drawn into
// binary and grey images, and the contours the perception library extracts from them.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "agarre/tracking/bspline.hpp"
#include "agarre/tracking/similarity.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::tracking::test {

// Control points r(theta) = radius (1 + depth cos(lobes theta)) at `count` angles, clockwise on
// the screen: a disk for depth 0, lobes with concavities between them for depth > ~0.2.
ClosedBSpline lobed_spline(cv::Point2d centre, double radius, int lobes, double depth, int count);
// A clockwise L-shaped outline with rounded corners (one concave corner).
ClosedBSpline l_spline(cv::Point2d centre, double size);

// The silhouette, anti-aliased at 1/16 px, as grey levels `object` on `background`, with
// Gaussian noise of `noise_sigma` grey levels (0: none).
cv::Mat render(const ClosedBSpline& spline, cv::Size size, int object, int background, double noise_sigma = 0.0,
               unsigned seed = 1);
// The largest object of a grey image with a light object, thresholded halfway (REQUIREs one).
vision::ObjectDescription describe(const cv::Mat& grey);
// The MPEG-7 silhouette `name` (e.g. "apple-1"); REQUIREs that the file exists.
vision::ObjectDescription mpeg7(const std::string& name);

// Largest distance between corresponding control points (px).
double max_control_distance(const ClosedBSpline& a, const ClosedBSpline& b);
// Largest distance between the samples at the same s (px).
double max_sample_distance(const ClosedBSpline& a, const ClosedBSpline& b, int samples = 200);

}  // namespace agarre::tracking::test
