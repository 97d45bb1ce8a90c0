// Automatic set-up of a closed approximating B-spline from a contour (thesis §4.4.2):
// initialisation from the k-cosine curvature, control points from intersections of tangents,
// refinement by splitting spans at the break location, deletion of control points in the two
// failure cases of the correspondence search.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agarre/tracking/bspline.hpp"
#include "agarre/tracking/characteristic_points.hpp"
#include "agarre/vision/contour.hpp"

namespace agarre::tracking {

struct SetupParams {
  CharacteristicParams characteristic;
  // The desired degree of accuracy E (px): the largest allowed error between the contour and
  // the spline (both ways, see SetupResult).
  double accuracy_px = 3.0;
  // Refinement iterations at most (one iteration splits every span that is too far, or
  // deletes the control points of the failed spans). 0 keeps the initial spline.
  int max_iterations = 10;
  // Knots added in the largest gaps when the curvature gives fewer (a disk has no extremum).
  int min_initial_knots = 6;
  // Half-width of the chord p_{i-h} p_{i+h} that gives the tangent at a knot, as a fraction
  // of the contour's points (at least 2 points).
  double tangent_fraction = 0.01;
  // How far along a spline normal a contour intersection is searched, as a fraction of the
  // contour's bounding-box diagonal: beyond it there is "no correspondence".
  double correspondence_range_fraction = 0.25;
  // Samples per span at which the normal correspondence is measured; fewer on a span shorter
  // than that many pixels, so that they stay at least 1 px apart along it.
  int samples_per_span = 8;
};

// Nullopt when the parameters are valid, else a sentence naming the parameter and its range.
std::optional<std::string> validate(const SetupParams& params);

struct SetupResult {
  bool ok = false;
  std::string reason;  // why not ok
  ClosedBSpline spline;
  // Contour index P of the knot where each span j starts (span j runs to knot j + 1).
  std::vector<int> knots;
  int initial_control_points = 0;
  int iterations = 0;             // refinement iterations performed
  int deleted_control_points = 0;  // by the two failure cases
  // Largest distance from a contour point to the spline (px): the achieved accuracy.
  double accuracy_px = 0.0;
  // Largest distance from a spline sample to its correspondence on the contour along the
  // spline normal (px), the thesis's error; infinite when a sample has no correspondence.
  double normal_error_px = 0.0;
  bool accuracy_reached = false;  // max(accuracy_px, normal_error_px) <= desired accuracy
};

// Preconditions: none; a contour too short for the k-cosine or invalid parameters give ok = false.
SetupResult set_up_bspline(const vision::Contour& contour, const SetupParams& params = {});

// The refinement of §4.4.2 started from `initial` instead of the characteristic points: a spline
// carried onto this contour from an earlier one (registered, so close to it), whose spans are
// split only where the contour now departs from it. Each span keeps its control point, its knot
// being the contour point nearest to where it starts (spans whose knots coincide are dropped, and
// so are those whose knots fall out of order, up to a tenth of them); ok = false, with a reason,
// when more do not run once round the contour in order (then set up from scratch).
SetupResult refine_bspline(const vision::Contour& contour, const ClosedBSpline& initial, const SetupParams& params = {});

// A local repair: the same refinement, measuring and splitting only the spans whose contour
// points include one farther than `tolerance_px` from `initial` (`distances`, one per contour
// point, as distances_to_spline gives them) and the spans beside them; the others are taken as
// they are. Its cost follows the part of the contour that moved away from the spline, not the
// contour's length. accuracy_px is the largest distance of a contour point (measured on the
// repaired spans, `distances` on the others); accuracy_reached says whether the repaired spans
// reached the desired accuracy.
SetupResult repair_bspline(const vision::Contour& contour, const ClosedBSpline& initial,
                           const std::vector<double>& distances, double tolerance_px, const SetupParams& params = {});

// Largest distance from a point of `points` to the closed polyline of `samples_per_span`
// samples per span of the spline (px).
double max_distance_to_spline(const std::vector<cv::Point2d>& points, const ClosedBSpline& spline,
                              int samples_per_span = 16);

// Each point's distance to the spline (into `distances`), measured as above with each span
// sampled at most `spacing_px` apart along it (and at most `max_samples_per_span` times): about
// as many samples as the contour has pixels, however many short spans a jagged outline's spline
// has (16 per span sampled a 3,000-point beetle's spline 12,000 times). Chords at most 1 px long
// stay within a few hundredths of a pixel of the spline wherever it turns no tighter than a 2 px
// radius. Returns the largest.
double distances_to_spline(const std::vector<cv::Point2d>& points, const ClosedBSpline& spline,
                           std::vector<double>& distances, double spacing_px = 1.0, int max_samples_per_span = 16);

}  // namespace agarre::tracking
