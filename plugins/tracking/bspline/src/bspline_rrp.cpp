#include "agarre/tracking/bspline_rrp.hpp"

#include <limits>

namespace agarre::tracking {

vision::Contour sampled_contour(const ClosedBSpline& spline, const SplineSampling& sampling) {
  vision::Contour contour;
  std::vector<cv::Point2d> samples;
  spline.sample(sampling.samples, samples);
  const int m = sampling.points_per_sample;
  contour.points.reserve(samples.size() * static_cast<std::size_t>(m));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const cv::Point2d& from = samples[i];
    const cv::Point2d& to = samples[(i + 1) % samples.size()];
    for (int j = 0; j < m; ++j) contour.points.push_back(from + (to - from) * (static_cast<double>(j) / m));
  }
  vision::set_m_samples(contour, m);
  return contour;
}

vision::ObjectDescription with_spline_contour(vision::ObjectDescription object, const ClosedBSpline& spline,
                                              const SplineSampling& sampling) {
  vision::Contour external = sampled_contour(spline, sampling);
  if (object.contours.empty())
    object.contours.push_back(std::move(external));
  else
    object.contours.front() = std::move(external);
  return object;
}

std::optional<vision::ReferencePosition> nearest_reference_position(const vision::Contour& sampled, cv::Point2d point) {
  int nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int p = 0; p < sampled.point_count(); ++p) {
    const cv::Point2d d = sampled.points[p] - point;
    if (d.dot(d) < best) best = d.dot(d), nearest = p;
  }
  if (nearest < 0) return std::nullopt;
  return vision::to_reference_position(sampled, nearest);
}

std::optional<cv::Point2d> point_of(const vision::Contour& sampled, vision::ReferencePosition position) {
  const std::optional<int> index = vision::to_point_index(sampled, position);
  if (!index) return std::nullopt;
  return sampled.points[*index];
}

std::optional<std::pair<cv::Point2d, cv::Point2d>> translate_points(const ClosedBSpline& before,
                                                                    const ClosedBSpline& after,
                                                                    const SplineSampling& sampling,
                                                                    cv::Point2d first, cv::Point2d second) {
  if (before.empty() || before.control_point_count() != after.control_point_count()) return std::nullopt;
  const vision::Contour from = sampled_contour(before, sampling);
  const vision::Contour to = sampled_contour(after, sampling);
  const auto rrp1 = nearest_reference_position(from, first);
  const auto rrp2 = nearest_reference_position(from, second);
  if (!rrp1 || !rrp2) return std::nullopt;
  const auto p1 = point_of(to, *rrp1);
  const auto p2 = point_of(to, *rrp2);
  if (!p1 || !p2) return std::nullopt;
  return std::pair{*p1, *p2};
}

}  // namespace agarre::tracking
