// The segment grid (PolylineIndex) of the contour a translator registers onto last, kept for the
// next translation onto the same contour: algorithm 5.2 translates every grasp of its tracking
// window onto the same new object, and each translation built the same grid again (about a
// quarter of a translation's time on a 2,000-point outline).
#pragma once

#include <memory>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/tracking/polyline_index.hpp"

namespace agarre::tracking {

class ContourIndexCache {
 public:
  // The grid of `points` (a closed polyline): the kept one when `points` has the same points as
  // the last contour asked for, else a new one. Valid until the next call.
  const PolylineIndex& index_of(const std::vector<cv::Point2d>& points);

 private:
  struct Indexed {
    std::vector<cv::Point2d> points;  // a copy: the grid refers to it, whatever becomes of the caller's
    PolylineIndex index;
    explicit Indexed(const std::vector<cv::Point2d>& contour) : points(contour), index(points) {}
  };
  std::unique_ptr<const Indexed> last_;
};

}  // namespace agarre::tracking
