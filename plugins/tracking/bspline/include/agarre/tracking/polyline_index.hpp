// A uniform grid over the segments of a closed polyline, so that nearest-point and line-crossing
// queries look at the segments near the query instead of all of them: the B-spline set-up, the
// registration and the translator ask thousands of them per frame on contours of up to a few
// thousand points (issue 24: the all-pairs loops cost a second per frame on complex outlines).
//
// Written here rather than taken from a k-d tree library (nanoflann indexes points): the
// queries are about segments (the nearest point on the polyline, where a normal crosses it), and
// a grid answers both with the same cells. Built in O(n + cells), about two cells per segment.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

namespace agarre::tracking {

class PolylineIndex {
 public:
  // `points` is a closed polyline (segment i joins points[i] and points[(i + 1) % n]); it must
  // outlive the index. An empty polyline answers nothing.
  explicit PolylineIndex(std::span<const cv::Point2d> points);

  struct Nearest {
    int segment = -1;       // i: the point lies on [points[i], points[i + 1]]
    double along = 0.0;     // from points[i] (0) to points[i + 1] (1)
    cv::Point2d point;
    double distance = 0.0;
  };
  // The point of the polyline nearest to p (exact; segments of zero length are skipped).
  Nearest nearest(cv::Point2d p) const;

  struct Crossing {
    int segment = -1;
    double along = 0.0;    // on the segment, as above
    double lambda = 0.0;   // the crossing is origin + lambda * direction
  };
  // Where the line origin + lambda * direction crosses the polyline with the smallest |lambda|,
  // within |lambda| <= range; nullopt when nothing crosses there (or direction is zero).
  std::optional<Crossing> nearest_crossing(cv::Point2d origin, cv::Point2d direction, double range) const;

  std::span<const cv::Point2d> points() const { return points_; }

 private:
  int cell_x(double x) const;
  int cell_y(double y) const;
  std::span<const int> cell(int cx, int cy) const;
  // Visits the cells the ray origin + t * unit (t_min <= t <= t_max) passes through, nearest
  // first; `visit(cx, cy, t_entry)` returns false to stop.
  template <class Visit>
  void walk(cv::Point2d origin, cv::Point2d unit, double t_min, double t_max, Visit&& visit) const;

  std::span<const cv::Point2d> points_;
  cv::Point2d low_;          // the grid's corner (the polyline's bounding box)
  double cell_size_ = 1.0;
  int columns_ = 0, rows_ = 0;
  std::vector<int> cell_start_;  // CSR: the segments of cell c are segments_[cell_start_[c] ..)
  std::vector<int> segments_;
};

}  // namespace agarre::tracking
