#include "agarre/tracking/spline_cache.hpp"

#include <algorithm>

namespace agarre::tracking {

std::shared_ptr<const CachedSpline> SplineCache::find(const std::vector<cv::Point2d>& contour) const {
  const std::lock_guard lock(mutex_);
  for (const auto& entry : entries_)
    if (entry->contour == contour) return entry;
  return nullptr;
}

std::shared_ptr<const CachedSpline> SplineCache::newest() const {
  const std::lock_guard lock(mutex_);
  return entries_.empty() ? nullptr : entries_.front();
}

std::shared_ptr<const CachedSpline> SplineCache::insert(CachedSpline entry) {
  const std::lock_guard lock(mutex_);
  for (auto known = entries_.begin(); known != entries_.end(); ++known) {
    if ((*known)->contour != entry.contour) continue;
    if ((*known)->checked || !entry.checked) return *known;
    entries_.erase(known);  // the checked spline of this contour replaces the registered one
    break;
  }
  entries_.push_front(std::make_shared<const CachedSpline>(std::move(entry)));
  while (static_cast<int>(entries_.size()) > std::max(capacity_, 1)) entries_.pop_back();
  return entries_.front();
}

void SplineCache::insert_refusal(std::vector<cv::Point2d> contour, std::string reason) {
  const std::lock_guard lock(mutex_);
  refusals_.emplace_front(std::move(contour), std::move(reason));
  while (static_cast<int>(refusals_.size()) > std::max(capacity_, 1)) refusals_.pop_back();
}

std::optional<std::string> SplineCache::refusal(const std::vector<cv::Point2d>& contour) const {
  const std::lock_guard lock(mutex_);
  for (const auto& [points, reason] : refusals_)
    if (points == contour) return reason;
  return std::nullopt;
}

}  // namespace agarre::tracking
