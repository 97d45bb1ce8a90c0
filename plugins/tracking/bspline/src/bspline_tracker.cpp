#include "agarre/tracking/bspline_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace agarre::tracking {

namespace {

// Bilinear grey level at (u, v); false outside the image.
bool grey_at(const cv::Mat& grey, cv::Point2d p, float& value) {
  const int u0 = static_cast<int>(std::floor(p.x));
  const int v0 = static_cast<int>(std::floor(p.y));
  if (u0 < 0 || v0 < 0 || u0 + 1 >= grey.cols || v0 + 1 >= grey.rows) return false;
  const float fu = static_cast<float>(p.x - u0), fv = static_cast<float>(p.y - v0);
  const uchar* top = grey.ptr<uchar>(v0) + u0;
  const uchar* bottom = grey.ptr<uchar>(v0 + 1) + u0;
  value = (1.f - fv) * ((1.f - fu) * top[0] + fu * top[1]) + fv * ((1.f - fu) * bottom[0] + fu * bottom[1]);
  return true;
}

// Offset of the vertex of the parabola through (-1, a), (0, b), (1, c), in [-0.5, 0.5].
double parabola_peak(double a, double b, double c) {
  const double curvature = a - 2.0 * b + c;
  if (curvature >= 0.0) return 0.0;
  return std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
}

void require(bool condition, const char* message) {
  if (!condition) throw std::invalid_argument(message);
}

}  // namespace

BSplineTracker::BSplineTracker(BSplineTrackerParams params) : params_(params) {
  require(params_.samples >= 8, "B-spline tracker: samples must be >= 8");
  require(params_.search_length_px >= 1.0 && params_.search_length_px <= 200.0,
          "B-spline tracker: search_length_px must be in [1, 200] px");
  require(params_.iterations >= 1 && params_.iterations <= 20, "B-spline tracker: iterations must be in [1, 20]");
  require(params_.min_edge_contrast > 0.0 && params_.min_edge_contrast <= 510.0,
          "B-spline tracker: min_edge_contrast must be in (0, 510] grey levels");
  require(params_.min_inlier_fraction > 0.0 && params_.min_inlier_fraction <= 1.0,
          "B-spline tracker: min_inlier_fraction must be in (0, 1]");
  require(params_.fit.min_outlier_px > 0.0 && params_.fit.mad_factor > 0.0 && params_.fit.rejection_rounds >= 0,
          "B-spline tracker: fit.min_outlier_px and fit.mad_factor must be > 0, fit.rejection_rounds >= 0");
  edge_sign_ = params_.polarity == EdgePolarity::dark_to_light   ? 1
               : params_.polarity == EdgePolarity::light_to_dark ? -1
                                                                 : 0;
}

void BSplineTracker::reset(ClosedBSpline spline) {
  spline_ = std::move(spline);
  if (params_.polarity == EdgePolarity::automatic) edge_sign_ = 0;
}

int BSplineTracker::measure(const cv::Mat& grey) {
  measurements_.clear();
  measured_signs_.clear();
  const int half = static_cast<int>(std::lround(params_.search_length_px));
  profile_.resize(static_cast<std::size_t>(2 * half + 3));
  for (int i = 0; i < params_.samples; ++i) {
    const double s = static_cast<double>(i) / params_.samples;
    const cv::Point2d p = spline_.point_at(s);
    const cv::Point2d n = spline_.normal_at(s);
    if (n.dot(n) == 0.0) continue;
    bool inside = true;
    for (int k = -half - 1; inside && k <= half + 1; ++k) inside = grey_at(grey, p + k * n, profile_[k + half + 1]);
    if (!inside) continue;
    // Central differences over two pixels along the (inward) normal, signed as expected.
    const auto step = [&](int k) {
      const double g = profile_[k + half + 2] - profile_[k + half];
      return edge_sign_ == 0 ? std::abs(g) : edge_sign_ * g;
    };
    int best = 0;
    double best_value = -1.0;
    for (int k = -half; k <= half; ++k)
      if (step(k) > best_value) best_value = step(k), best = k;
    if (best_value < params_.min_edge_contrast) continue;
    const double offset = std::abs(best) < half ? parabola_peak(step(best - 1), best_value, step(best + 1)) : 0.0;
    measurements_.push_back({p, n, best + offset});
    measured_signs_.push_back(profile_[best + half + 2] > profile_[best + half] ? 1 : -1);
  }
  return static_cast<int>(measurements_.size());
}

TrackResult BSplineTracker::track(const cv::Mat& grey) {
  TrackResult result;
  if (spline_.empty()) {
    result.reason = "the tracker has no spline: call reset() with the spline of the previous image";
    return result;
  }
  if (grey.empty() || grey.type() != CV_8UC1) {
    result.reason = "the image must be a non-empty 8-bit grey image (CV_8UC1)";
    return result;
  }
  const ClosedBSpline start = spline_;
  const int needed = std::max(4, static_cast<int>(std::ceil(params_.min_inlier_fraction * params_.samples)));
  for (int iteration = 0; iteration < params_.iterations; ++iteration) {
    if (edge_sign_ == 0 && measure(grey) > 0) {
      int balance = 0;
      for (int sign : measured_signs_) balance += sign;
      edge_sign_ = balance >= 0 ? 1 : -1;
    }
    result.measured = measure(grey);
    const SimilarityFit fit = fit_similarity(measurements_, params_.fit, inlier_);
    result.inliers = fit.inliers;
    result.rms_residual_px = fit.rms_residual_px;
    if (result.measured < needed || !fit.ok || fit.inliers < needed) {
      spline_ = start;
      result.reason = "too few edges along the spline normals: " + std::to_string(fit.inliers) + " of " +
                      std::to_string(params_.samples) + " samples, " + std::to_string(needed) + " needed";
      return result;
    }
    spline_.transform(fit.motion.linear(), fit.motion.translation);
    result.motion = fit.motion.after(result.motion);
    ++result.iterations;
    const cv::Point2d moved = fit.motion.apply(spline_.point(0.0)) - spline_.point(0.0);
    if (std::hypot(moved.x, moved.y) < 0.02 && std::abs(fit.motion.scale - 1.0) < 1e-4) break;  // converged
  }
  result.ok = true;
  return result;
}

}  // namespace agarre::tracking
