// Curvature functions of resampled closed contours and the matching of their peaks (thesis
// §5.3.3, table 5.5): helpers of the homography translation.
#pragma once

#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/vision/contour.hpp"

namespace agarre::tracking {

// `count` points evenly spaced along the closed polygon, starting at its first point.
void resample_closed(std::span<const cv::Point2d> polygon, int count, std::vector<cv::Point2d>& out);

// Turn of the contour at each sample, 180 minus the k-torsion angle (deg; 0 straight, larger at
// sharper corners). `scratch` holds the samples as a contour.
void turning_function(std::span<const cv::Point2d> samples, int k, vision::Contour& scratch, std::vector<double>& out);

// Up to `count` peaks of the cyclic function, highest first, no two within `radius` samples,
// each at least `min_value`, at sub-sample positions (parabola through the peak and its neighbours).
std::vector<double> cyclic_peaks(std::span<const double> values, int count, int radius, double min_value);

// Shifts s (samples) for which values_b[i + s] best matches values_a[i] over the whole cycle:
// those within `tie_ratio` of the lowest squared difference, local minima only, best first.
std::vector<int> cyclic_alignments(std::span<const double> a, std::span<const double> b, double tie_ratio);

// Sub-sample position t in b, within [centre - range, centre + range], whose neighbourhood of
// half-width `half_width` in b best matches that of `position` in a (sum of squared differences).
double match_neighbourhood(std::span<const double> a, double position, std::span<const double> b, double centre,
                           int range, int half_width);

// The point at a fractional cyclic index of the samples (linear interpolation).
cv::Point2d point_at(std::span<const cv::Point2d> samples, double position);

}  // namespace agarre::tracking
