// The contour described by a B-spline's samples (thesis §4.4.5) and the RRP coordinates of
// points on it (§4.5, §5.3.1): the samples at s = i / N are the reference points, the
// contour points between them are interpolated along the chords. Because the samples move
// with the spline under translations, rotations and changes of scale, so do the RRP
// coordinates: the same (Ref, Interp) names the same point of the object in every image.
#pragma once

#include <optional>
#include <utility>

#include "agarre/tracking/bspline.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::tracking {

struct SplineSampling {
  int samples = 100;          // N reference points, at s = i / N
  int points_per_sample = 4;  // contour points from one reference point to the next (Interp 0 .. this - 1)
};

// Clockwise when the spline is. Preconditions: !spline.empty(), samples >= 3, points_per_sample >= 1.
vision::Contour sampled_contour(const ClosedBSpline& spline, const SplineSampling& sampling);

// The object with its external contour replaced by the spline's sampled contour (holes kept),
// so that grasp::GraspDescription's RRP coordinates refer to the spline samples.
vision::ObjectDescription with_spline_contour(vision::ObjectDescription object, const ClosedBSpline& spline,
                                              const SplineSampling& sampling);

// (Ref, Interp) of the sampled-contour point nearest to `point`; nullopt for an empty contour
// or one without reference points.
std::optional<vision::ReferencePosition> nearest_reference_position(const vision::Contour& sampled, cv::Point2d point);
// The point (Ref, Interp) names; nullopt when it names none.
std::optional<cv::Point2d> point_of(const vision::Contour& sampled, vision::ReferencePosition position);

// The grasp points expressed on `before` carried to `after` through their RRP coordinates
// (§5.3.1); both splines must have the same number of control points (one moved rigidly).
std::optional<std::pair<cv::Point2d, cv::Point2d>> translate_points(const ClosedBSpline& before,
                                                                    const ClosedBSpline& after,
                                                                    const SplineSampling& sampling,
                                                                    cv::Point2d first, cv::Point2d second);

}  // namespace agarre::tracking
