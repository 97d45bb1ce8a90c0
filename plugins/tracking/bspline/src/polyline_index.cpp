#include "agarre/tracking/polyline_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace agarre::tracking {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

double cross(cv::Point2d a, cv::Point2d b) { return a.x * b.y - a.y * b.x; }

// The cells per segment the grid aims at: fewer cells make more segments per cell, more cells
// more empty cells per query.
constexpr double kCellsPerSegment = 2.0;

}  // namespace

PolylineIndex::PolylineIndex(std::span<const cv::Point2d> points) : points_(points) {
  const std::size_t n = points.size();
  if (n == 0) return;
  cv::Point2d high = points.front();
  low_ = points.front();
  double length = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    low_ = {std::min(low_.x, points[i].x), std::min(low_.y, points[i].y)};
    high = {std::max(high.x, points[i].x), std::max(high.y, points[i].y)};
    length += cv::norm(points[(i + 1) % n] - points[i]);
  }
  const double width = high.x - low_.x, height = high.y - low_.y;
  // At least the mean segment length (a segment crosses a few cells), and large enough that the
  // box holds about kCellsPerSegment cells per segment: O(n) cells whatever the shape.
  cell_size_ = std::max({std::sqrt(width * height / (kCellsPerSegment * static_cast<double>(n))),
                         length / static_cast<double>(n), 1e-9 + 1e-9 * std::max(width, height)});
  columns_ = static_cast<int>(width / cell_size_) + 1;
  rows_ = static_cast<int>(height / cell_size_) + 1;

  // The cells each segment crosses, as (cell, segment) pairs in segment order, then sorted into
  // compressed rows. Each point's cell is computed once: most segments lie within one cell.
  std::vector<int> point_cell(n);
  for (std::size_t i = 0; i < n; ++i) point_cell[i] = cell_y(points[i].y) * columns_ + cell_x(points[i].x);
  std::vector<std::pair<int, int>> entries;
  entries.reserve(n + n / 2);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = i + 1 == n ? 0 : i + 1;
    const int segment = static_cast<int>(i);
    if (point_cell[i] == point_cell[next]) {
      entries.emplace_back(point_cell[i], segment);
      continue;
    }
    const cv::Point2d a = points[i], b = points[next];
    const double segment_length = cv::norm(b - a);
    const cv::Point2d unit = segment_length > 0.0 ? (b - a) / segment_length : cv::Point2d(1.0, 0.0);
    walk(a, unit, 0.0, segment_length, [&](int cx, int cy, double) {
      entries.emplace_back(cy * columns_ + cx, segment);
      return true;
    });
  }
  cell_start_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
  for (const auto& [c, segment] : entries) ++cell_start_[static_cast<std::size_t>(c) + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  segments_.resize(entries.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (const auto& [c, segment] : entries)
    segments_[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = segment;
}

int PolylineIndex::cell_x(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - low_.x) / cell_size_)), 0, columns_ - 1);
}
int PolylineIndex::cell_y(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - low_.y) / cell_size_)), 0, rows_ - 1);
}

std::span<const int> PolylineIndex::cell(int cx, int cy) const {
  const std::size_t c = static_cast<std::size_t>(cy) * columns_ + cx;
  return {segments_.data() + cell_start_[c], static_cast<std::size_t>(cell_start_[c + 1] - cell_start_[c])};
}

template <class Visit>
void PolylineIndex::walk(cv::Point2d origin, cv::Point2d unit, double t_min, double t_max, Visit&& visit) const {
  // Clip the ray to the grid's box (slabs), then step from cell to cell (Amanatides and Woo).
  double t0 = t_min, t1 = t_max;
  const double box[2][2] = {{low_.x, low_.x + columns_ * cell_size_}, {low_.y, low_.y + rows_ * cell_size_}};
  const double o[2] = {origin.x, origin.y}, d[2] = {unit.x, unit.y};
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (o[axis] < box[axis][0] || o[axis] > box[axis][1]) return;
      continue;
    }
    double near = (box[axis][0] - o[axis]) / d[axis], far = (box[axis][1] - o[axis]) / d[axis];
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near), t1 = std::min(t1, far);
  }
  if (t0 > t1) return;
  const cv::Point2d start = origin + t0 * unit;
  int cx = cell_x(start.x), cy = cell_y(start.y);
  const int step_x = unit.x > 0.0 ? 1 : -1, step_y = unit.y > 0.0 ? 1 : -1;
  const auto next_boundary = [&](double o_axis, double d_axis, int c, double low) {
    if (d_axis == 0.0) return infinity;
    const double boundary = low + (c + (d_axis > 0.0 ? 1 : 0)) * cell_size_;
    return (boundary - o_axis) / d_axis;
  };
  double t_next_x = next_boundary(origin.x, unit.x, cx, low_.x);
  double t_next_y = next_boundary(origin.y, unit.y, cy, low_.y);
  const double delta_x = unit.x != 0.0 ? cell_size_ / std::abs(unit.x) : infinity;
  const double delta_y = unit.y != 0.0 ? cell_size_ / std::abs(unit.y) : infinity;
  double t = t0;
  while (true) {
    if (!visit(cx, cy, t)) return;
    if (t_next_x < t_next_y) {
      t = t_next_x, t_next_x += delta_x, cx += step_x;
    } else {
      t = t_next_y, t_next_y += delta_y, cy += step_y;
    }
    if (t > t1 || cx < 0 || cy < 0 || cx >= columns_ || cy >= rows_) return;
  }
}

PolylineIndex::Nearest PolylineIndex::nearest(cv::Point2d p) const {
  Nearest best;
  best.distance = infinity;
  if (points_.empty()) return best;
  const std::size_t n = points_.size();
  const auto consider = [&](int i) {
    const cv::Point2d a = points_[static_cast<std::size_t>(i)], b = points_[(static_cast<std::size_t>(i) + 1) % n];
    const cv::Point2d ab = b - a;
    const double length2 = ab.dot(ab);
    if (length2 == 0.0) return;  // a repeated point: its neighbours' segments end there
    const double along = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
    const cv::Point2d q = a + along * ab;
    const double distance = cv::norm(p - q);
    if (distance < best.distance) best = {i, along, q, distance};
  };
  const int cx = cell_x(p.x), cy = cell_y(p.y);
  for (int r = 0;; ++r) {
    // Ring r: the cells of the (2r + 1) block around (cx, cy) that are not in the block r - 1.
    const int x0 = cx - r, x1 = cx + r, y0 = cy - r, y1 = cy + r;
    for (int y = std::max(y0, 0); y <= std::min(y1, rows_ - 1); ++y) {
      if (y == y0 || y == y1) {
        for (int x = std::max(x0, 0); x <= std::min(x1, columns_ - 1); ++x)
          for (const int i : cell(x, y)) consider(i);
        continue;
      }
      if (x0 >= 0)
        for (const int i : cell(x0, y)) consider(i);
      if (x1 < columns_ && x1 != x0)
        for (const int i : cell(x1, y)) consider(i);
    }
    // The nearest cell outside the block: any segment there is at least this far.
    double bound = infinity;
    if (x0 > 0) bound = std::min(bound, p.x - (low_.x + x0 * cell_size_));
    if (x1 < columns_ - 1) bound = std::min(bound, low_.x + (x1 + 1) * cell_size_ - p.x);
    if (y0 > 0) bound = std::min(bound, p.y - (low_.y + y0 * cell_size_));
    if (y1 < rows_ - 1) bound = std::min(bound, low_.y + (y1 + 1) * cell_size_ - p.y);
    if (bound == infinity) break;  // the block covers the grid
    if (best.distance <= bound) return best;
  }
  if (best.segment < 0) best = {0, 0.0, points_.front(), cv::norm(p - points_.front())};  // every point the same
  return best;
}

std::optional<PolylineIndex::Crossing> PolylineIndex::nearest_crossing(cv::Point2d origin, cv::Point2d direction,
                                                                        double range) const {
  const double norm = cv::norm(direction);
  if (points_.empty() || !(norm > 0.0)) return std::nullopt;
  const cv::Point2d unit = direction / norm;
  const std::size_t n = points_.size();
  std::optional<Crossing> best;
  double best_abs = range * norm;  // in units of the unit direction
  const auto consider = [&](int i) {
    const cv::Point2d a = points_[static_cast<std::size_t>(i)], b = points_[(static_cast<std::size_t>(i) + 1) % n];
    const cv::Point2d ab = b - a;
    const double denominator = cross(unit, ab);
    if (std::abs(denominator) <= 1e-12 * cv::norm(ab)) return;  // parallel (or a zero-length segment)
    const cv::Point2d from_origin = a - origin;
    const double t = cross(from_origin, ab) / denominator;
    const double along = cross(from_origin, unit) / denominator;
    if (along < 0.0 || along > 1.0 || std::abs(t) > best_abs) return;
    if (best && std::abs(t) == best_abs && i > best->segment) return;  // a shared vertex: the lower segment
    best_abs = std::abs(t);
    best = Crossing{i, along, t / norm};
  };
  // Both halves of the line, walked outwards together: each out to a reach, then the next
  // stretch of each to twice the reach, until the reach passes the best crossing. Walking one
  // half to the end first went as far as `range` (a quarter of a contour's size, for the set-up's
  // normals) whenever the crossing was on the other side, as it is for half of them.
  const auto visit = [&](int cx, int cy, double t_entry) {
    if (t_entry > best_abs) return false;
    for (const int i : cell(cx, cy)) consider(i);
    return true;
  };
  for (double walked = 0.0, reach = cell_size_;; reach *= 2.0) {
    const double until = std::min(reach, best_abs);
    for (const double sign : {1.0, -1.0}) walk(origin, sign * unit, walked, until, visit);
    if (until >= best_abs) break;  // every cell nearer than the best crossing was visited
    walked = until;
  }
  return best;
}

}  // namespace agarre::tracking
