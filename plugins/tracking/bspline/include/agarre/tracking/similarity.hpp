// A similarity transform of the image plane (4 d.o.f.: translation, rotation, scale), the
// motion of a rigidly moved active contour (thesis §5.3.1), and its robust least-squares fit
// to displacements measured along normals.
#pragma once

#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

namespace agarre::tracking {

// x -> scale * R(angle) x + translation; angle clockwise on the screen (from +u towards +v).
struct Similarity {
  double scale = 1.0;
  double angle_rad = 0.0;
  cv::Point2d translation;

  cv::Matx22d linear() const;
  cv::Point2d apply(cv::Point2d p) const;
  // (this after first)(x) = this(first(x)).
  Similarity after(const Similarity& first) const;
  // The similarity about a centre: x -> c + s R (x - c) + t.
  static Similarity about(cv::Point2d centre, double scale, double angle_rad, cv::Point2d shift);
};

// One measurement: the point moved by `displacement_px` along the unit `normal` (the aperture
// problem leaves the tangential motion unmeasured).
struct NormalMeasurement {
  cv::Point2d point;
  cv::Point2d normal;
  double displacement_px = 0.0;
};

struct SimilarityFitParams {
  // A measurement is an outlier when its residual exceeds max(min_outlier_px, mad_factor *
  // 1.4826 * median absolute residual) (px); the fit is redone without the outliers.
  double min_outlier_px = 1.5;
  double mad_factor = 3.0;
  int rejection_rounds = 2;
};

struct SimilarityFit {
  bool ok = false;  // false with fewer than 4 measurements (or 4 inliers)
  Similarity motion;
  int inliers = 0;
  double rms_residual_px = 0.0;  // of the inliers
};

// Least squares on n_i . (T(p_i) - p_i) = d_i, linearised in (s cos a - 1, s sin a, tx, ty),
// which is exact for a similarity: T(p) = p + [a' -b'; b' a'] p + t. `inlier` (resized) flags
// the measurements kept.
SimilarityFit fit_similarity(std::span<const NormalMeasurement> measurements, const SimilarityFitParams& params,
                             std::vector<char>& inlier);

}  // namespace agarre::tracking
