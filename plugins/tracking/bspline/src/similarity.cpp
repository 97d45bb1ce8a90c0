#include "agarre/tracking/similarity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace agarre::tracking {

cv::Matx22d Similarity::linear() const {
  const double c = scale * std::cos(angle_rad), s = scale * std::sin(angle_rad);
  return {c, -s, s, c};
}

cv::Point2d Similarity::apply(cv::Point2d p) const { return cv::Point2d(linear() * cv::Vec2d(p.x, p.y)) + translation; }

Similarity Similarity::after(const Similarity& first) const {
  Similarity composed;
  composed.scale = scale * first.scale;
  composed.angle_rad = std::remainder(angle_rad + first.angle_rad, 2.0 * std::numbers::pi);
  composed.translation = apply(first.translation);
  return composed;
}

Similarity Similarity::about(cv::Point2d centre, double scale, double angle_rad, cv::Point2d shift) {
  Similarity t{scale, angle_rad, {}};
  t.translation = centre + shift - cv::Point2d(t.linear() * cv::Vec2d(centre.x, centre.y));
  return t;
}

namespace {

struct Solution {
  bool ok = false;
  Eigen::Vector4d x = Eigen::Vector4d::Zero();  // (a', b', tx, ty) about the centre
};

Eigen::Vector4d row_of(const NormalMeasurement& m, cv::Point2d centre) {
  const cv::Point2d q = m.point - centre;
  return {m.normal.x * q.x + m.normal.y * q.y, m.normal.y * q.x - m.normal.x * q.y, m.normal.x, m.normal.y};
}

Solution solve(std::span<const NormalMeasurement> ms, const std::vector<char>& inlier, cv::Point2d centre) {
  Eigen::Matrix4d normal_matrix = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  int used = 0;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    if (!inlier[i]) continue;
    const Eigen::Vector4d r = row_of(ms[i], centre);
    normal_matrix += r * r.transpose();
    rhs += r * ms[i].displacement_px;
    ++used;
  }
  Solution solution;
  if (used < 4) return solution;
  // A tiny ridge, relative to each pair of unknowns of the same units, keeps unobservable
  // motions (the rotation of a disk) at zero instead of noise, with a bias of ~1e-12.
  const double linear_ridge = 1e-12 * (normal_matrix(0, 0) + normal_matrix(1, 1));
  const double shift_ridge = 1e-12 * (normal_matrix(2, 2) + normal_matrix(3, 3));
  normal_matrix.diagonal() += Eigen::Vector4d(linear_ridge, linear_ridge, shift_ridge, shift_ridge);
  solution.x = normal_matrix.ldlt().solve(rhs);
  solution.ok = solution.x.allFinite();
  return solution;
}

}  // namespace

SimilarityFit fit_similarity(std::span<const NormalMeasurement> measurements, const SimilarityFitParams& params,
                             std::vector<char>& inlier) {
  inlier.assign(measurements.size(), 1);
  SimilarityFit fit;
  if (measurements.size() < 4) return fit;
  cv::Point2d centre;
  for (const NormalMeasurement& m : measurements) centre += m.point;
  centre /= static_cast<double>(measurements.size());

  std::vector<double> residuals(measurements.size());
  std::vector<double> sorted;
  Solution solution = solve(measurements, inlier, centre);
  for (int round = 0; solution.ok && round <= params.rejection_rounds; ++round) {
    for (std::size_t i = 0; i < measurements.size(); ++i)
      residuals[i] = std::abs(row_of(measurements[i], centre).dot(solution.x) - measurements[i].displacement_px);
    if (round == params.rejection_rounds) break;
    sorted.assign(residuals.begin(), residuals.end());
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double threshold = std::max(params.min_outlier_px, params.mad_factor * 1.4826 * sorted[sorted.size() / 2]);
    for (std::size_t i = 0; i < measurements.size(); ++i) inlier[i] = residuals[i] <= threshold;
    solution = solve(measurements, inlier, centre);
  }
  if (!solution.ok) return fit;
  double sum2 = 0.0;
  for (std::size_t i = 0; i < measurements.size(); ++i)
    if (inlier[i]) ++fit.inliers, sum2 += residuals[i] * residuals[i];
  const double a = 1.0 + solution.x[0], b = solution.x[1];
  fit.motion = Similarity::about(centre, std::hypot(a, b), std::atan2(b, a), {solution.x[2], solution.x[3]});
  fit.rms_residual_px = fit.inliers > 0 ? std::sqrt(sum2 / fit.inliers) : 0.0;
  fit.ok = fit.inliers >= 4 && fit.motion.scale > 0.0;
  return fit;
}

}  // namespace agarre::tracking
