// A uniform grid over segments for nearest-segment queries (private to sim/geometry): the
// distances of the collision-piece error (boundary_distance.cpp, collision_pieces.cpp) in about
// constant time per query instead of one pass over the whole outline.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace agarre::sim::detail {

struct Segment {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
};

struct NearestSegment {
  double distance_m = 0.0;
  std::size_t segment = 0;
  double t = 0.0;  // the nearest point is a + t (b - a)
};

class SegmentGrid {
 public:
  // `extra` widens the grid to the points that will be queried (queries outside still work, but
  // cost more).
  explicit SegmentGrid(std::vector<Segment> segments, const std::vector<Eigen::Vector2d>& extra = {});

  const std::vector<Segment>& segments() const { return segments_; }

  // The nearest segment to p (the grid must have at least one segment).
  NearestSegment nearest(const Eigen::Vector2d& p) const;

  // Calls visit(segment index) once for each segment that may meet the box [lo, hi].
  template <typename Visit>
  void for_each_in_box(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, Visit&& visit) const {
    const auto [x0, y0] = cell_of(lo);
    const auto [x1, y1] = cell_of(hi);
    ++stamp_;
    for (long y = y0; y <= y1; ++y) {
      for (long x = x0; x <= x1; ++x) {
        for (const std::uint32_t s : cells_[index(x, y)]) {
          if (seen_[s] == stamp_) continue;
          seen_[s] = stamp_;
          visit(static_cast<std::size_t>(s));
        }
      }
    }
  }

 private:
  std::pair<long, long> cell_of(const Eigen::Vector2d& p) const;
  std::size_t index(long x, long y) const { return static_cast<std::size_t>(y * nx_ + x); }

  std::vector<Segment> segments_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_m_ = 1.0;
  long nx_ = 1;
  long ny_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
  mutable std::vector<std::uint64_t> seen_;
  mutable std::uint64_t stamp_ = 0;
};

// Distance from p to the segment, and the parameter of the nearest point.
double distance_to_segment(const Eigen::Vector2d& p, const Segment& s, double* t = nullptr);

}  // namespace agarre::sim::detail
