// The splines of the objects seen last, one per external contour, shared by the B-spline
// translators that see the same objects: the grasp tracker translates each frame's grasp from
// the object the stereo translation has already fitted a spline to (thesis §5.3.1: a spline is
// set up once and then tracked). Entries are immutable and handed out by shared pointer, so a
// translator may keep using one that another evicts; the cache itself is thread-safe.
#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/tracking/bspline.hpp"
#include "agarre/vision/contour.hpp"

namespace agarre::tracking {

struct CachedSpline {
  std::vector<cv::Point2d> contour;  // the key: the object's external contour points
  cv::Point2d centroid;              // of the object, for the initial pose of a carried spline
  double area_px2 = 0.0;
  ClosedBSpline spline;
  vision::Contour sampled;  // the samples that carry the RRP coordinates (empty until checked)
  bool set_up = true;       // else tracked: registered on this contour from an earlier object's
  // Known to stand for a set-up on this contour (set up or refined on it, or checked against
  // it). Else it was only registered onto it by a translation: it is checked, and refined if
  // need be, when a translation starts from this object, so that a spline nothing translates
  // from (the right image's) is never checked.
  bool checked = true;
  // Control points per contour point of the set-up it descends from: a tracked spline repaired
  // again and again only gains control points, and is set up afresh once it is too much denser
  // than its set-up (per contour point, since the contour grows as the camera approaches).
  double set_up_density = 0.0;
};

class SplineCache {
 public:
  explicit SplineCache(int capacity) : capacity_(capacity) {}

  // The entry of exactly this contour, or null.
  std::shared_ptr<const CachedSpline> find(const std::vector<cv::Point2d>& contour) const;
  // The entry added last, or null.
  std::shared_ptr<const CachedSpline> newest() const;
  // Adds the entry (the oldest is dropped beyond the capacity), unless one of the same contour
  // is there already that is checked, or is not and neither is the entry: returns the one kept.
  std::shared_ptr<const CachedSpline> insert(CachedSpline entry);

  // A set-up refused on this contour, and why. The set-up is deterministic: on the same contour
  // it would be refused again, and algorithm 5.2 translates from an object once per cycle while
  // it stays in the tracking window (a refused set-up on a 1,200-point beetle costs 2 ms, and it
  // was paid again on the next cycle before the search).
  void insert_refusal(std::vector<cv::Point2d> contour, std::string reason);
  std::optional<std::string> refusal(const std::vector<cv::Point2d>& contour) const;

 private:
  const int capacity_;
  mutable std::mutex mutex_;
  std::deque<std::shared_ptr<const CachedSpline>> entries_;  // newest first
  std::deque<std::pair<std::vector<cv::Point2d>, std::string>> refusals_;  // newest first
};

}  // namespace agarre::tracking
