#include "segment_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agarre::sim::detail {

double distance_to_segment(const Eigen::Vector2d& p, const Segment& s, double* t) {
  const Eigen::Vector2d ab = s.b - s.a;
  const double length2 = ab.squaredNorm();
  const double u = length2 > 0.0 ? std::clamp((p - s.a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  if (t) *t = u;
  return (p - (s.a + u * ab)).norm();
}

SegmentGrid::SegmentGrid(std::vector<Segment> segments, const std::vector<Eigen::Vector2d>& extra)
    : segments_(std::move(segments)) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  double length = 0.0;
  for (const Segment& s : segments_) {
    lo = lo.cwiseMin(s.a).cwiseMin(s.b);
    hi = hi.cwiseMax(s.a).cwiseMax(s.b);
    length += (s.b - s.a).norm();
  }
  for (const Eigen::Vector2d& p : extra) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (segments_.empty() || !lo.allFinite() || !hi.allFinite()) {
    cells_.assign(1, {});
    return;
  }
  // About two segments' worth of length per cell, and at most ~250,000 cells.
  const Eigen::Vector2d size = (hi - lo).cwiseMax(1e-9);
  cell_m_ = std::max({2.0 * length / static_cast<double>(segments_.size()), std::sqrt(size.x() * size.y() / 2.5e5), 1e-9});
  nx_ = static_cast<long>(std::floor(size.x() / cell_m_)) + 1;
  ny_ = static_cast<long>(std::floor(size.y() / cell_m_)) + 1;
  origin_ = lo;
  cells_.assign(static_cast<std::size_t>(nx_ * ny_), {});
  seen_.assign(segments_.size(), 0);
  // Walk each segment in steps of at most a cell and register the 3 x 3 cells around each step:
  // a superset of the cells the segment crosses.
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    const int steps = static_cast<int>(std::ceil((s.b - s.a).norm() / cell_m_)) + 1;
    long last_x = -10, last_y = -10;
    for (int k = 0; k <= steps; ++k) {
      const auto [cx, cy] = cell_of(s.a + (s.b - s.a) * (static_cast<double>(k) / steps));
      if (cx == last_x && cy == last_y) continue;
      last_x = cx;
      last_y = cy;
      for (long y = std::max(0L, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y) {
        for (long x = std::max(0L, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x) {
          std::vector<std::uint32_t>& cell = cells_[index(x, y)];
          if (cell.empty() || cell.back() != i) cell.push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
  }
}

std::pair<long, long> SegmentGrid::cell_of(const Eigen::Vector2d& p) const {
  const long x = static_cast<long>(std::floor((p.x() - origin_.x()) / cell_m_));
  const long y = static_cast<long>(std::floor((p.y() - origin_.y()) / cell_m_));
  return {std::clamp(x, 0L, nx_ - 1), std::clamp(y, 0L, ny_ - 1)};
}

NearestSegment SegmentGrid::nearest(const Eigen::Vector2d& p) const {
  NearestSegment best;
  best.distance_m = std::numeric_limits<double>::infinity();
  const auto consider = [&](std::size_t s) {
    double t = 0.0;
    const double d = distance_to_segment(p, segments_[s], &t);
    if (d < best.distance_m) best = {d, s, t};
  };
  const auto [cx, cy] = cell_of(p);
  ++stamp_;
  const long rings = std::max(nx_, ny_);
  for (long r = 0; r <= rings; ++r) {
    for (long y = cy - r; y <= cy + r; ++y) {
      if (y < 0 || y >= ny_) continue;
      const bool edge_row = (y == cy - r || y == cy + r);
      for (long x = cx - r; x <= cx + r; x += (edge_row ? 1 : 2 * r)) {
        if (x >= 0 && x < nx_) {
          for (const std::uint32_t s : cells_[index(x, y)]) {
            if (seen_[s] == stamp_) continue;
            seen_[s] = stamp_;
            consider(s);
          }
        }
      }
    }
    // Segments not seen yet are registered only in cells at least r + 1 rings away, at least r
    // cells from p (or from its projection on the grid, when p lies outside: no nearer).
    if (best.distance_m <= static_cast<double>(r) * cell_m_) break;
  }
  if (!std::isfinite(best.distance_m)) {
    for (std::size_t s = 0; s < segments_.size(); ++s) consider(s);
  }
  return best;
}

}  // namespace agarre::sim::detail
