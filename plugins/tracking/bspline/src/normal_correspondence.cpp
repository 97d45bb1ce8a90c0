#include "normal_correspondence.hpp"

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

NormalCorrespondence intersect_normal(const PolylineIndex& contour, cv::Point2d origin, cv::Point2d normal,
                                      double range) {
  NormalCorrespondence result;
  const auto crossing = contour.nearest_crossing(origin, normal, range);
  if (!crossing) return result;
  const std::size_t n = contour.points().size();
  const auto i = static_cast<std::size_t>(crossing->segment);
  result.found = true;
  result.signed_distance = crossing->lambda;
  result.point = origin + crossing->lambda * normal;
  result.contour_index = static_cast<int>(crossing->along < 0.5 ? i : (i + 1) % n);
  return result;
}

}  // namespace agarre::tracking
