#include "agarre/control/template_corners.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <Eigen/Eigenvalues>

namespace agarre::control {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

// 180° minus the angle at p_i between p_{i-k} and p_{i+k} (the k-cosine, [163] in the thesis):
// 0 on a straight contour, 90 at a right-angled corner.
std::vector<double> turn_deg(const std::vector<cv::Point2d>& p, int k) {
  const int n = static_cast<int>(p.size());
  std::vector<double> turn(p.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    const cv::Point2d a = p[static_cast<std::size_t>((i - k + n) % n)] - p[static_cast<std::size_t>(i)];
    const cv::Point2d b = p[static_cast<std::size_t>((i + k) % n)] - p[static_cast<std::size_t>(i)];
    const double norms = std::hypot(a.x, a.y) * std::hypot(b.x, b.y);
    if (norms <= 0.0) continue;
    const double c = std::clamp(a.dot(b) / norms, -1.0, 1.0);
    turn[static_cast<std::size_t>(i)] = 180.0 - std::acos(c) * kRadToDeg;
  }
  return turn;
}

int cyclic_distance(int a, int b, int n) {
  const int d = std::abs(a - b) % n;
  return std::min(d, n - d);
}

// Total-least-squares line through the points: centroid and principal direction.
struct Line {
  Eigen::Vector2d point;
  Eigen::Vector2d direction;
};

Line fit_line(const std::vector<cv::Point2d>& p, int first, int count) {
  const int n = static_cast<int>(p.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (int j = 0; j < count; ++j) {
    const cv::Point2d& q = p[static_cast<std::size_t>((first + j) % n)];
    mean += Eigen::Vector2d(q.x, q.y);
  }
  mean /= count;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (int j = 0; j < count; ++j) {
    const cv::Point2d& q = p[static_cast<std::size_t>((first + j) % n)];
    const Eigen::Vector2d d = Eigen::Vector2d(q.x, q.y) - mean;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  return {mean, eig.eigenvectors().col(1)};  // the largest eigenvalue's vector
}

std::optional<Eigen::Vector2d> intersect(const Line& a, const Line& b) {
  Eigen::Matrix2d m;
  m << a.direction, -b.direction;
  if (std::abs(m.determinant()) < 1e-6) return std::nullopt;
  const Eigen::Vector2d t = m.partialPivLu().solve(b.point - a.point);
  return a.point + t(0) * a.direction;
}

}  // namespace

CornerDetection template_corners(const vision::Contour& contour, const CornerParams& params) {
  CornerDetection out;
  const std::vector<cv::Point2d>& p = contour.points;
  const int n = contour.point_count();
  const int k = std::max(3, static_cast<int>(std::lround(params.k_fraction * n)));
  if (n < 8 * k) {
    out.error = "the contour has " + std::to_string(n) + " points, too few to find four corners on it";
    return out;
  }
  const std::vector<double> turn = turn_deg(p, k);
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return turn[static_cast<std::size_t>(a)] > turn[static_cast<std::size_t>(b)]; });
  // Strongest peaks first; a weaker point near a chosen corner belongs to that corner.
  const int suppression = std::max(k, static_cast<int>(std::lround(params.suppression_fraction * n)));
  std::vector<int> peaks;
  for (const int i : order) {
    if (turn[static_cast<std::size_t>(i)] < params.min_corner_turn_deg || peaks.size() == 5) break;
    const bool near_a_peak =
        std::any_of(peaks.begin(), peaks.end(), [&](int c) { return cyclic_distance(c, i, n) < suppression; });
    if (!near_a_peak) peaks.push_back(i);
  }
  if (peaks.size() != 4) {
    out.error = peaks.size() < 4 ? "found " + std::to_string(peaks.size()) +
                                       " corners turning the contour by at least " +
                                       std::to_string(static_cast<int>(params.min_corner_turn_deg)) +
                                       " degrees; a rectangular template has 4"
                                 : std::string("found more than 4 corners: the template is not a rectangle");
    return out;
  }
  std::sort(peaks.begin(), peaks.end());

  // Side j runs from corner j to corner j + 1; fit it away from the rounded corners.
  std::array<Line, 4> sides;
  for (int j = 0; j < 4; ++j) {
    const int from = peaks[static_cast<std::size_t>(j)];
    const int to = peaks[static_cast<std::size_t>((j + 1) % 4)];
    const int length = (to - from + n) % n;
    const int margin = std::min(k, length / 4);
    Line& side = sides[static_cast<std::size_t>(j)];
    side = fit_line(p, from + margin, std::max(2, length - 2 * margin));
    const cv::Point2d travel = p[static_cast<std::size_t>(to)] - p[static_cast<std::size_t>(from)];
    if (side.direction.dot(Eigen::Vector2d(travel.x, travel.y)) < 0.0) side.direction = -side.direction;
    // Clockwise on the screen (v down), the object is on the right of the way: out is (dy, -dx).
    side.point += params.edge_offset_px * Eigen::Vector2d(side.direction.y(), -side.direction.x());
  }
  TemplateCorners corners;
  for (int j = 0; j < 4; ++j) {
    const auto c = intersect(sides[static_cast<std::size_t>((j + 3) % 4)], sides[static_cast<std::size_t>(j)]);
    if (!c) {
      out.error = "two consecutive sides of the template are parallel: not a rectangle";
      return out;
    }
    corners.corners[static_cast<std::size_t>(j)] = {c->x(), c->y()};
    corners.turn_deg[static_cast<std::size_t>(j)] = turn[static_cast<std::size_t>(peaks[static_cast<std::size_t>(j)])];
  }
  out.corners = corners;
  return out;
}

}  // namespace agarre::control
