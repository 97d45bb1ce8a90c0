// A B-spline active contour moved rigidly from image to image (thesis §5.3.1, [20, 160]):
// edges are searched along the normals at the spline samples, a similarity transform is fitted
// to the measured displacements, and the control points are moved by it, so that the samples,
// and the RRP coordinates on them, keep naming the same points of the object.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "agarre/tracking/bspline.hpp"
#include "agarre/tracking/similarity.hpp"

namespace agarre::tracking {

// Which grey-level step along the inward normal is the object's edge.
enum class EdgePolarity {
  automatic,         // the sign most samples see in the first tracked image, kept afterwards
  dark_to_light,     // grey level rises going into the object (a light object)
  light_to_dark,     // grey level falls going into the object (a dark object)
};

struct BSplineTrackerParams {
  int samples = 100;              // measurement points on the spline, at s = i / samples
  double search_length_px = 12.0;  // searched on each side of the spline along the normal
  int iterations = 3;             // search + fit rounds per image
  // Smallest grey-level difference over two pixels along the normal that counts as an edge.
  double min_edge_contrast = 10.0;
  // The step fails (the spline is not moved) when fewer samples than this fraction find an
  // edge and are kept by the fit.
  double min_inlier_fraction = 0.3;
  EdgePolarity polarity = EdgePolarity::automatic;
  SimilarityFitParams fit;
};

struct TrackResult {
  bool ok = false;
  std::string reason;   // why not ok
  Similarity motion;    // from the spline's previous pose to the new one
  int measured = 0;     // samples with an edge, in the last iteration
  int inliers = 0;      // of those, kept by the robust fit
  double rms_residual_px = 0.0;
  int iterations = 0;
};

class BSplineTracker final {
 public:
  // Throws std::invalid_argument naming the parameter when a value is out of range.
  explicit BSplineTracker(BSplineTrackerParams params = {});

  // The spline's pose in the previous image (e.g. set_up_bspline() on its contour).
  void reset(ClosedBSpline spline);
  const ClosedBSpline& spline() const { return spline_; }
  const BSplineTrackerParams& params() const { return params_; }
  // Sign of the inward grey-level step: +1 rising, -1 falling, 0 not yet known.
  int edge_sign() const { return edge_sign_; }

  // Moves the spline onto the object in `grey` (CV_8UC1). On failure the spline stays put.
  TrackResult track(const cv::Mat& grey);

 private:
  // Fills measurements_ from the edges along the normals; returns how many were found.
  int measure(const cv::Mat& grey);

  BSplineTrackerParams params_;
  ClosedBSpline spline_;
  int edge_sign_ = 0;
  // Reused between calls.
  std::vector<NormalMeasurement> measurements_;
  std::vector<int> measured_signs_;
  std::vector<float> profile_;
  std::vector<char> inlier_;
};

}  // namespace agarre::tracking
