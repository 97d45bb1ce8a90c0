// Contour geometry for the baseline grasps: normals, orientation, inside tests, nearest points.
#include <algorithm>
#include <cmath>
#include <limits>

#include "agarre/baselines/baseline_grasps.hpp"

namespace agarre::baselines {

double signed_area2(const std::vector<cv::Point2d>& ring) {
  double a = 0.0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d& p = ring[i];
    const cv::Point2d& q = ring[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return a;
}

cv::Point2d inward_normal(const std::vector<cv::Point2d>& ring, int i, int k) {
  const int n = static_cast<int>(ring.size());
  if (n < 3) return {0.0, 0.0};
  k = std::max(1, std::min(k, (n - 1) / 2));
  const cv::Point2d t = ring[static_cast<std::size_t>((i + k) % n)] - ring[static_cast<std::size_t>(((i - k) % n + n) % n)];
  const double length = std::hypot(t.x, t.y);
  if (length < 1e-12) return {0.0, 0.0};
  // The interior of a counter-clockwise ring lies on the left of its tangent, whatever way the
  // image's v axis points.
  const cv::Point2d left{-t.y / length, t.x / length};
  return signed_area2(ring) > 0.0 ? left : -left;
}

bool inside(const std::vector<cv::Point2d>& ring, cv::Point2d p) {
  bool in = false;
  const std::size_t n = ring.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const cv::Point2d& a = ring[i];
    const cv::Point2d& b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

int nearest_index(const std::vector<cv::Point2d>& ring, cv::Point2d p) {
  int best = -1;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const cv::Point2d d = ring[i] - p;
    const double d2 = d.dot(d);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = static_cast<int>(i);
    }
  }
  return best;
}

}  // namespace agarre::baselines
