#include "agarre/tracking/grasp_tracker.hpp"

#include <stdexcept>
#include <tuple>
#include <utility>

#include "agarre/tracking/circular_grasp.hpp"

namespace agarre::tracking {

std::string_view to_string(TrackingStatus status) {
  switch (status) {
    case TrackingStatus::none: return "none";
    case TrackingStatus::new_grasp: return "new";
    case TrackingStatus::tracked: return "tracked";
    case TrackingStatus::recovered_from_window: return "recovered_from_window";
    case TrackingStatus::unstable: return "unstable";
  }
  return "unknown";
}

void validate(const TrackerParams& params) {
  grasp::validate(params.search);
  if (params.evaluation_tolerance < 0 || params.evaluation_tolerance > 5)
    throw std::invalid_argument("evaluation_tolerance must be in [0, 5] (five tests), got " +
                                std::to_string(params.evaluation_tolerance));
  if (params.window_size < 1)
    throw std::invalid_argument("window_size must be at least 1, got " + std::to_string(params.window_size));
  validate(params.filter);
}

GraspTracker::GraspTracker(TrackerParams params, std::unique_ptr<GraspTranslator> translator)
    : params_(std::move(params)), translator_(std::move(translator)), searcher_(params_.search),
      filter_(params_.filter) {
  validate(params_);
  if (!translator_) throw std::invalid_argument("the grasp tracker needs a translator");
}

void GraspTracker::reset() {
  window_.clear();
  filter_.reset();
  output_ = {};
  tracking_clear_ = false;
}

void GraspTracker::set_gripper(const grasp::GripperModel& gripper) {
  searcher_.set_gripper(gripper);
  params_.search.evaluation.gripper = gripper;
}

bool GraspTracker::stable(const std::optional<grasp::GraspEvaluation>& evaluation) const {
  return evaluation && evaluation->feasible && evaluation->failing <= params_.evaluation_tolerance;
}

bool GraspTracker::pads_still_clear(const grasp::GraspDescription& grasp) const {
  return !tracking_clear_ || pads_.pads_clear(grasp.point1(), grasp.point2(), searcher_.params().evaluation.gripper);
}

std::optional<grasp::GraspEvaluation> GraspTracker::evaluate(const grasp::GraspDescription& grasp) const {
  return grasp::evaluate_grasp(grasp.object(), grasp.location1(), grasp.location2(), params_.search.evaluation);
}

void GraspTracker::accept(grasp::GraspDescription grasp, grasp::GraspEvaluation evaluation, TrackingStatus status) {
  if (params_.circular_grasp_angle_rad && is_circular(grasp.object())) {
    if (auto turned = diameter_grasp(grasp, *params_.circular_grasp_angle_rad)) {
      if (const auto turned_evaluation = evaluate(*turned); stable(turned_evaluation)) {
        grasp = std::move(*turned);
        evaluation = *turned_evaluation;
        output_.turned_to_preferred_angle = true;
      }
    }
  }
  output_.status = status;
  output_.evaluation = evaluation;
  output_.grasp = grasp;
  window_.push_back(std::move(grasp));
  while (static_cast<int>(window_.size()) > params_.window_size) window_.pop_front();
}

bool GraspTracker::try_search(const vision::ObjectDescription& object) {
  output_.searched = true;
  searcher_.search(object, search_result_);
  if (search_result_.status != grasp::SearchStatus::ok || !search_result_.best) {
    output_.reason = "the grasp search found no grasp: " + search_result_.reason;
    return false;
  }
  const grasp::GraspEvaluation& evaluation = search_result_.candidates.front().evaluation;
  std::optional<grasp::GraspDescription> chosen = search_result_.best;
  const grasp::GraspCandidate* candidate = &search_result_.candidates.front();
  // With the pads checked, the clear candidates rank first whatever the tests they fail: the first
  // that is stable is the one to track (clear if any clear one is, else the thesis's order).
  if (!stable(evaluation) && params_.search.check_finger_pads) {
    candidate = nullptr;
    for (const grasp::GraspCandidate& c : search_result_.candidates)
      if (stable(c.evaluation)) {
        candidate = &c;
        break;
      }
    if (candidate)
      chosen = grasp::GraspDescription::from_location(object, params_.search.evaluation.gripper, candidate->first,
                                                      candidate->second);
  }
  if (!candidate || !chosen || !stable(candidate->evaluation)) {
    output_.reason = "the grasp search's best grasp fails " + std::to_string(evaluation.failing) +
                     " tests, more than evaluation_tolerance " + std::to_string(params_.evaluation_tolerance);
    return false;
  }
  window_.clear();  // the new grasp is not the continuation of the earlier ones' history
  filter_.reset();
  tracking_clear_ = params_.search.check_finger_pads && !candidate->pads_blocked;
  accept(std::move(*chosen), candidate->evaluation, TrackingStatus::new_grasp);
  output_.reason = "a new grasp was searched for";
  if (params_.search.check_finger_pads && candidate->pads_blocked)
    output_.reason += "; no stable grasp has both finger pads clear of the object: a pad may meet the object";
  return true;
}

const TrackingOutput& GraspTracker::step(const vision::ObjectDescription& object) {
  output_ = {};
  if (window_.empty()) {
    if (!try_search(object)) output_.status = TrackingStatus::none;
    finish();
    return output_;
  }
  if (tracking_clear_) pads_.set_object(object);
  std::optional<grasp::GraspDescription> last_translated;
  std::optional<grasp::GraspEvaluation> last_evaluation;
  // From the end of the window back: the last applied grasp first.
  for (int i = static_cast<int>(window_.size()) - 1; i >= 0; --i) {
    TranslationResult translated = translator_->translate(window_[static_cast<std::size_t>(i)], object);
    ++output_.translations;
    if (!translated.ok()) continue;
    const auto evaluation = evaluate(*translated.grasp);
    if (i == static_cast<int>(window_.size()) - 1) {
      last_translated = translated.grasp;
      last_evaluation = evaluation;
    }
    if (stable(evaluation) && pads_still_clear(*translated.grasp)) {
      const bool last = i == static_cast<int>(window_.size()) - 1;
      output_.reason = last ? "the last grasp, translated, passes the evaluation"
                            : "the last grasp failed; grasp " + std::to_string(window_.size() - 1 - i) +
                                  " steps back in the tracking window passes";
      accept(std::move(*translated.grasp), *evaluation,
             last ? TrackingStatus::tracked : TrackingStatus::recovered_from_window);
      finish();
      return output_;
    }
  }
  if (try_search(object)) {
    finish();
    return output_;
  }
  // Not to interrupt the tracking: the last grasp, although it fails the evaluation.
  output_.status = TrackingStatus::unstable;
  output_.reason = "no grasp of the tracking window passes the evaluation and " + output_.reason +
                   "; the last grasp is kept although unstable";
  if (last_translated) {
    output_.grasp = std::move(last_translated);
    output_.evaluation = last_evaluation;
  } else {
    output_.grasp = window_.back();
  }
  finish();
  return output_;
}

void GraspTracker::finish() {
  if (!output_.grasp) return;
  std::tie(output_.point1, output_.point2) = filter_.update(output_.grasp->point1(), output_.grasp->point2());
  output_.predicted = filter_.predicted();
}

}  // namespace agarre::tracking
