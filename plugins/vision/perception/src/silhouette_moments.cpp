// Principal axes from the second-order central moments (thesis §5.2.5, [187]).
#include "agarre/vision/silhouette_moments.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace agarre::vision {

namespace {
// Below this relative difference of the principal moments the axes are not defined. The
// central moments of a symmetric pixel set are equal in exact arithmetic; cv::moments forms
// them from raw moments (m20 - m10 * u_c), which leaves a relative error of about 1e-12.
constexpr double isotropy_tolerance = 1e-9;
}  // namespace

SilhouetteMoments silhouette_moments(double area_px2, cv::Point2d centroid, double mu20, double mu11, double mu02) {
  SilhouetteMoments s;
  s.area_px2 = area_px2;
  if (area_px2 <= 0.0) return s;
  s.centroid = centroid;
  s.mu20 = mu20;
  s.mu11 = mu11;
  s.mu02 = mu02;
  const double mean = 0.5 * (mu20 + mu02);
  const double radius = std::hypot(0.5 * (mu20 - mu02), mu11);
  s.inertia_min = mean - radius;
  s.inertia_max = mean + radius;
  s.axes_defined = radius > isotropy_tolerance * mean;
  // tan(2a) = 2 mu11 / (mu20 - mu02); atan2 picks the branch that minimises the inertia.
  s.min_inertia_angle_rad = s.axes_defined ? 0.5 * std::atan2(2.0 * mu11, mu20 - mu02) : 0.0;
  // atan2(-0.0, negative) is -pi: keep the documented range (-pi/2, pi/2].
  if (s.min_inertia_angle_rad <= -0.5 * CV_PI) s.min_inertia_angle_rad += CV_PI;
  const double c = std::cos(s.min_inertia_angle_rad);
  const double sn = std::sin(s.min_inertia_angle_rad);
  s.min_inertia_axis = {c, sn};
  s.max_inertia_axis = {-sn, c};
  return s;
}

SilhouetteMoments silhouette_moments(const cv::Moments& m, cv::Point2d origin) {
  if (m.m00 <= 0.0) return {};
  return silhouette_moments(m.m00, cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) + origin, m.mu20, m.mu11, m.mu02);
}

SilhouetteMoments silhouette_moments(const cv::Mat& mask, cv::Point2d origin) {
  return silhouette_moments(cv::moments(mask, true), origin);
}

}  // namespace agarre::vision
