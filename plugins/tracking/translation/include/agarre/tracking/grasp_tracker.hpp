// The grasp search and tracking filter (thesis §5.4, algorithm 5.2): search on the first object,
// then translate and evaluate the last grasp on each new object, fall back on the tracking window
// of earlier grasps, search again, and as a last resort keep the last grasp as unstable.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/tracking/grasp_translator.hpp"
#include "agarre/tracking/point_filter.hpp"

namespace agarre::tracking {

enum class TrackingStatus {
  none,                   // nothing tracked and the search found no stable grasp
  new_grasp,              // found by a search (first object, or every tracked grasp failed)
  tracked,                // the last grasp translated to this object passes the evaluation
  recovered_from_window,  // the last grasp failed, an earlier one of the window passes
  unstable,               // nothing passes and the search failed: the last grasp, kept anyway
};

std::string_view to_string(TrackingStatus status);

struct TrackerParams {
  grasp::SearchParams search;  // the search and, through search.evaluation, the evaluation
  // Grasp evaluation tolerance: how many of the five tests (α1, α2, β1, β2, γ) a grasp may fail
  // and still be kept (1 in most of the thesis's experiments).
  int evaluation_tolerance = 1;
  int window_size = 10;  // grasps kept in the tracking window, >= 1
  PointFilterParams filter;
  // On a circular object (circular_grasp.hpp), the grasp is held along this image direction
  // (rad, from +u towards +v: the fingers' line at the target), when it passes the evaluation
  // there; unset: the thesis's tracking alone.
  std::optional<double> circular_grasp_angle_rad;
};

// Throws std::invalid_argument naming the parameter when a value is out of range.
void validate(const TrackerParams& params);

struct TrackingOutput {
  TrackingStatus status = TrackingStatus::none;
  std::string reason;  // a sentence saying what happened
  std::optional<grasp::GraspDescription> grasp;     // on the current object (unstable: see below)
  std::optional<grasp::GraspEvaluation> evaluation;  // of `grasp` on the current object
  // The grasp points after smoothing or prediction (the grasp's own points when the filter is off).
  cv::Point2d point1, point2;
  std::optional<std::pair<cv::Point2d, cv::Point2d>> predicted;  // Kalman: expected at the next step
  int translations = 0;  // grasps translated on this step (1 + the window grasps tried)
  bool searched = false;
  bool turned_to_preferred_angle = false;  // a circular object's grasp held along circular_grasp_angle_rad
};

class GraspTracker final {
 public:
  // Throws std::invalid_argument when a parameter is out of range or the translator is null.
  GraspTracker(TrackerParams params, std::unique_ptr<GraspTranslator> translator);
  // One step of algorithm 5.2 on the next object of the sequence. For `unstable` the grasp is the
  // last one translated to this object when the translation succeeded (with its failing
  // evaluation), else the last grasp on its own object with no evaluation.
  const TrackingOutput& step(const vision::ObjectDescription& object);
  void reset();
  // The gripper for the next steps' evaluations and searches (its opening in pixels follows the
  // object's depth); throws std::invalid_argument when not usable, leaving the tracker unchanged.
  void set_gripper(const grasp::GripperModel& gripper);

  const std::deque<grasp::GraspDescription>& window() const { return window_; }
  const TrackerParams& params() const { return params_; }
  GraspTranslator& translator() { return *translator_; }

 private:
  bool stable(const std::optional<grasp::GraspEvaluation>& evaluation) const;
  bool pads_still_clear(const grasp::GraspDescription& grasp) const;
  std::optional<grasp::GraspEvaluation> evaluate(const grasp::GraspDescription& grasp) const;
  bool try_search(const vision::ObjectDescription& object);
  void accept(grasp::GraspDescription grasp, grasp::GraspEvaluation evaluation, TrackingStatus status);
  void finish();

  TrackerParams params_;
  std::unique_ptr<GraspTranslator> translator_;
  grasp::GraspSearcher searcher_;
  grasp::SearchResult search_result_;
  std::deque<grasp::GraspDescription> window_;  // oldest first; back() is the last applied grasp
  // With search.check_finger_pads: the grasps tracked were found with both pads clear, so a
  // translation whose pads meet this object (the contact slid into a slit as the camera came
  // closer) fails like an evaluation; a search's fallback, blocked already, is not checked.
  bool tracking_clear_ = false;
  grasp::PadChecker pads_;  // this step's object
  GraspPointFilter filter_;
  TrackingOutput output_;
};

}  // namespace agarre::tracking
