// Test scenes for the grasp translation: a shape's mask seen through known similarities and
// homographies (planes seen from camera poses), with contour noise, and its objects.
#pragma once

#include <string>
#include <utility>

#include <opencv2/core.hpp>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::tracking::test {

// An asymmetric plate with a notch and a bevelled corner, about 500 contour points, centred in
// a 640x480 mask.
cv::Mat plate_mask();
// An MPEG-7 silhouette scaled to fit 200 px, centred in a 640x480 mask; empty when unreadable.
cv::Mat mpeg7_mask(const std::string& name);

// Similarity about the image centre: rotation (deg, clockwise on the screen), scale, shift.
cv::Matx33d similarity(double angle_deg, double scale, cv::Point2d shift);
// The homography from the mask's pixels to the image of a camera looking at the mask laid on a
// plane (1 mm per mask pixel) at `distance_m`, the plane turned by tilt_x, tilt_y (deg) about
// its centre; the camera is the simulated head's left camera (camera library projection).
cv::Matx33d plane_view(double tilt_x_deg, double tilt_y_deg, double distance_m);

// The mask warped by `h` (anti-aliased), with Gaussian grey noise of `noise_sigma` added before
// thresholding (contour noise), and its largest object. `rng_seed` makes the noise repeatable.
vision::ObjectDescription view(const cv::Mat& mask, const cv::Matx33d& h, double noise_sigma = 0.0,
                               int rng_seed = 1);
vision::ObjectDescription describe(const cv::Mat& binary);

cv::Point2d apply(const cv::Matx33d& h, cv::Point2d p);

grasp::SearchParams search_params();
// The best grasp on the object (REQUIREs that there is one).
grasp::GraspDescription best_grasp(const vision::ObjectDescription& object);

// Larger distance between the points and their true positions.
double point_error(std::pair<cv::Point2d, cv::Point2d> found, std::pair<cv::Point2d, cv::Point2d> truth);

}  // namespace agarre::tracking::test
