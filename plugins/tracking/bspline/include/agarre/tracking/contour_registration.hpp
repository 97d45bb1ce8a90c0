// Carrying a B-spline rigidly onto another contour of the same object (thesis §5.3.1): the
// contour-to-contour counterpart of the B-spline tracker, which measures edges in an image.
// Each sample of the spline is paired with the nearest point of the new contour, the
// displacement along the spline normal is measured, and a similarity transform is fitted to
// the displacements (point-to-line ICP restricted to 4 d.o.f.) until the spline stops moving.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agarre/tracking/bspline.hpp"
#include "agarre/tracking/polyline_index.hpp"
#include "agarre/tracking/similarity.hpp"

namespace agarre::tracking {

struct ContourRegistrationParams {
  int samples = 100;          // spline samples paired with the contour, at s = i / samples
  int max_iterations = 20;    // pairing + fit rounds at most
  // A pair is kept when its distance is at most this fraction of the spline's bounding-box
  // diagonal and the contour runs the same way as the spline there (tangents within 60 deg):
  // the far side of a thin part is never taken for the near one.
  double max_distance_fraction = 0.2;
  // The registration fails when fewer samples than this fraction are kept by the final fit.
  double min_inlier_fraction = 0.5;
  // Outliers only beyond 3 px (the tracker's 1.5 px is for edges in grey images): on a roundish
  // silhouette the few samples on its corners are what fixes the rotation, and a tighter
  // rejection drops them while they are still moving in, letting the spline slide along the contour.
  SimilarityFitParams fit{3.0, 3.0, 2};
};

// Nullopt when the parameters are valid, else a sentence naming the parameter and its range.
std::optional<std::string> validate(const ContourRegistrationParams& params);

struct RegistrationResult {
  bool ok = false;
  std::string reason;          // why not ok
  Similarity motion;           // from the spline's pose before the call to the one after
  int iterations = 0;
  int inliers = 0;             // samples kept by the last fit
  double rms_residual_px = 0.0;  // of those samples, along the normals, after the last fit
};

// Moves `spline` onto `contour` (the index of a closed polyline, the object's contour as
// extracted: clockwise). On failure the spline is left where it was. Each sample's partner is
// found through the index: O(samples) per round, not O(samples x contour points).
RegistrationResult register_to_contour(ClosedBSpline& spline, const PolylineIndex& contour,
                                       const ContourRegistrationParams& params = {});

}  // namespace agarre::tracking
