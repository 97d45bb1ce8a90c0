#include "agarre/tracking/contour_registration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>


namespace agarre::tracking {

namespace {

// The tangents of spline and contour must agree within 60 degrees for a pair to count.
constexpr double kMinTangentCosine = 0.5;

double bounding_diagonal(const std::vector<cv::Point2d>& points) {
  cv::Point2d low(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  cv::Point2d high = -low;
  for (const cv::Point2d& p : points) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y)};
  }
  return std::hypot(high.x - low.x, high.y - low.y);
}

}  // namespace

std::optional<std::string> validate(const ContourRegistrationParams& params) {
  if (params.samples < 8 || params.samples > 10000) return "registration samples must be in [8, 10000]";
  if (params.max_iterations < 1 || params.max_iterations > 100) return "registration max_iterations must be in [1, 100]";
  if (!(params.max_distance_fraction > 0.0 && params.max_distance_fraction <= 1.0))
    return "registration max_distance_fraction must be in (0, 1]";
  if (!(params.min_inlier_fraction > 0.0 && params.min_inlier_fraction <= 1.0))
    return "registration min_inlier_fraction must be in (0, 1]";
  if (!(params.fit.min_outlier_px > 0.0 && params.fit.mad_factor > 0.0 && params.fit.rejection_rounds >= 0))
    return "registration fit.min_outlier_px and fit.mad_factor must be > 0, fit.rejection_rounds >= 0";
  return std::nullopt;
}

RegistrationResult register_to_contour(ClosedBSpline& spline, const PolylineIndex& contour,
                                       const ContourRegistrationParams& params) {
  RegistrationResult result;
  if (const auto invalid = validate(params)) {
    result.reason = *invalid;
    return result;
  }
  if (spline.empty() || contour.points().size() < 3) {
    result.reason = spline.empty() ? "the spline is empty" : "the contour has fewer than 3 points";
    return result;
  }
  const ClosedBSpline start = spline;
  std::vector<cv::Point2d> samples;
  spline.sample(params.samples, samples);
  const double range = params.max_distance_fraction * bounding_diagonal(samples);
  const int needed = std::max(4, static_cast<int>(std::ceil(params.min_inlier_fraction * params.samples)));

  std::vector<NormalMeasurement> measurements;
  std::vector<char> inlier;
  measurements.reserve(static_cast<std::size_t>(params.samples));
  for (int iteration = 0; iteration < params.max_iterations; ++iteration) {
    measurements.clear();
    for (int i = 0; i < params.samples; ++i) {
      const double s = static_cast<double>(i) / params.samples;
      const cv::Point2d p = spline.point_at(s);
      const cv::Point2d normal = spline.normal_at(s);
      if (normal.dot(normal) == 0.0) continue;
      const PolylineIndex::Nearest q = contour.nearest(p);
      if (q.segment < 0 || q.distance > range) continue;
      const std::size_t n = contour.points().size();
      const cv::Point2d run = contour.points()[(static_cast<std::size_t>(q.segment) + 1) % n] -
                              contour.points()[static_cast<std::size_t>(q.segment)];
      const cv::Point2d tangent = spline.unit_tangent(s * spline.span_count());
      if (run.dot(tangent) < kMinTangentCosine * cv::norm(run)) continue;
      measurements.push_back({p, normal, (q.point - p).dot(normal)});
    }
    const SimilarityFit fit = fit_similarity(measurements, params.fit, inlier);
    result.inliers = fit.inliers;
    result.rms_residual_px = fit.rms_residual_px;
    if (!fit.ok || fit.inliers < needed) {
      spline = start;
      result.motion = {};
      result.reason = "the spline does not match the contour: " + std::to_string(fit.inliers) + " of " +
                      std::to_string(params.samples) + " samples paired, " + std::to_string(needed) + " needed";
      return result;
    }
    const cv::Point2d anchor = spline.point(0.0);
    const cv::Point2d moved = fit.motion.apply(anchor) - anchor;
    spline.transform(fit.motion.linear(), fit.motion.translation);
    result.motion = fit.motion.after(result.motion);
    ++result.iterations;
    if (std::hypot(moved.x, moved.y) < 0.01 && std::abs(fit.motion.scale - 1.0) < 1e-5) break;  // converged
  }
  result.ok = true;
  return result;
}

}  // namespace agarre::tracking
