#include "normal_correspondence.hpp"

#include <algorithm>
#include <cmath>

namespace agarre::tracking {

namespace {
double cross(cv::Point2d a, cv::Point2d b) { return a.x * b.y - a.y * b.x; }
}  // namespace

bool intersect_lines(cv::Point2d a, cv::Point2d na, cv::Point2d b, cv::Point2d nb, double& lambda, double& mu) {
  const double denominator = cross(na, nb);
  const double scale = std::sqrt(na.dot(na) * nb.dot(nb));
  if (std::abs(denominator) <= 1e-12 * scale) return false;
  const cv::Point2d ab = b - a;
  lambda = cross(ab, nb) / denominator;
  mu = cross(ab, na) / denominator;
  return true;
}

NormalCorrespondence intersect_normal(const std::vector<cv::Point2d>& contour, cv::Point2d origin,
                                      cv::Point2d normal, double range) {
  NormalCorrespondence best;
  double best_abs = range;
  const std::size_t n = contour.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d a = contour[i];
    const cv::Point2d b = contour[(i + 1) % n];
    double lambda = 0.0, mu = 0.0;
    if (!intersect_lines(origin, normal, a, b - a, lambda, mu)) continue;
    if (mu < 0.0 || mu > 1.0 || std::abs(lambda) > best_abs) continue;
    best_abs = std::abs(lambda);
    best.found = true;
    best.signed_distance = lambda;
    best.point = origin + lambda * normal;
    best.contour_index = static_cast<int>(mu < 0.5 ? i : (i + 1) % n);
  }
  return best;
}

double distance_to_segment(cv::Point2d p, cv::Point2d a, cv::Point2d b) {
  const cv::Point2d ab = b - a;
  const double length2 = ab.dot(ab);
  const double along = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  const cv::Point2d d = p - (a + along * ab);
  return std::sqrt(d.dot(d));
}

}  // namespace agarre::tracking
