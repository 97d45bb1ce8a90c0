#include "agarre/tracking/contour_index_cache.hpp"

namespace agarre::tracking {

const PolylineIndex& ContourIndexCache::index_of(const std::vector<cv::Point2d>& points) {
  if (!last_ || last_->points != points) last_ = std::make_unique<const Indexed>(points);
  return last_->index;
}

}  // namespace agarre::tracking
