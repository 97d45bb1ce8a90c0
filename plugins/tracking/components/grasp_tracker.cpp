// tracking.grasp_tracker: the grasp search and tracking filter (thesis §5.4, algorithm 5.2).
//
//            +-------------------------+
//   object ->|  tracking.grasp_tracker |--> grasp, evaluation (text), status
//  depth_m ->|                         |
//            +-------------------------+
// On the first object (or when nothing is tracked) a grasp is searched; on each later object
// the last grasp is translated and evaluated, then the tracking window, then a new search, and
// as a last resort the last grasp is kept as unstable. The grasp carries its evaluation on this
// object. No object, no outputs. `lost` is raised once when a tracked grasp becomes unstable or
// none. With max_opening_m (and finger_pads), the gripper's opening (and pads) is projected at the
// object's depth: the depth_m input (the stereo points', fed back) once it has a value, else the
// depth_m parameter.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "agarre/failure_log.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/plugin.hpp"
#include "agarre/tracking/grasp_tracker.hpp"
#include "agarre/vision/port_types.hpp"
#include "search_parameters.hpp"
#include "translator_choice.hpp"

namespace agarre::tracking {
namespace {

PointFilterMode filter_mode(const std::string& name) {
  if (name == "exponential") return PointFilterMode::exponential;
  if (name == "moving_average") return PointFilterMode::moving_average;
  if (name == "kalman") return PointFilterMode::kalman;
  return PointFilterMode::none;
}

class GraspTrackerComponent final : public Component {
 public:
  GraspTrackerComponent() {
    declare_parameter("translation", translation_, std::string("moments"), kTranslationDoc).one_of(translation_names());
    declare_parameter("evaluation_tolerance", params_.evaluation_tolerance, 1,
                      "Tests of the five (alpha1, alpha2, beta1, beta2, gamma) a translated grasp may fail and still be "
                      "kept")
        .range(0, 5)
        .units("tests");
    declare_parameter("window_size", params_.window_size, 10,
                      "Grasps kept in the tracking window, tried from the most recent back when the last one fails")
        .range(1, 1000)
        .units("grasps");
    declare_parameter("smoothing", smoothing_, std::string("none"),
                      "Filter on the grasp points over the recent history (thesis §7.3): none, exponential, "
                      "moving_average or kalman (constant velocity, also predicts)")
        .one_of({"none", "exponential", "moving_average", "kalman"});
    PointFilterParams& filter = params_.filter;
    declare_parameter("exponential_weight", filter.exponential_weight, 0.5,
                      "smoothing=exponential: weight of the new grasp point against the smoothed one")
        .range(1e-6, 1.0);
    declare_parameter("average_length", filter.average_length, 5, "smoothing=moving_average: grasp points averaged")
        .range(1, 1000)
        .units("steps");
    declare_parameter("kalman_acceleration_px", filter.kalman_acceleration_px, 1.0,
                      "smoothing=kalman: standard deviation of the unmodelled acceleration of a grasp point")
        .range(1e-6, 1e4)
        .units("px/step^2");
    declare_parameter("kalman_measurement_px", filter.kalman_measurement_px, 2.0,
                      "smoothing=kalman: standard deviation of a measured grasp point")
        .range(1e-6, 1e4)
        .units("px");
    declare_parameter("hold_circular_grasps", hold_circular_, false,
                      "On a circular object (a disk, a washer: its contour shows no turn), hold the grasp along "
                      "circular_grasp_angle_deg; off: the thesis's tracking alone");
    declare_parameter("circular_grasp_angle_deg", circular_angle_deg_, 0.0,
                      "hold_circular_grasps: the image direction of the grasp line, from +u towards +v (the fingers' "
                      "line at the target)")
        .range(-360.0, 360.0)
        .units("deg");
    grasp::declare_search_parameters([this](auto&&... a) -> ParamSpec& { return declare_parameter(a...); }, search_);
  }

  Status configure() override {
    if (auto error = search_.resolve()) return Status::refuse(*error);
    params_.search = search_.params;
    params_.filter.mode = filter_mode(smoothing_);
    params_.circular_grasp_angle_rad.reset();
    if (hold_circular_) params_.circular_grasp_angle_rad = circular_angle_deg_ * M_PI / 180.0;
    try {
      tracker_ = std::make_unique<GraspTracker>(params_, make_translator(translation_));
    } catch (const std::invalid_argument& e) {
      return Status::refuse(e.what());
    }
    return Status::success();
  }

  Status start() override {
    tracker_->reset();
    tracker_->set_gripper(search_.params.evaluation.gripper);
    applied_depth_m_ = 0.0;
    holding_ = false;
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const vision::ObjectDescription* object = object_.get();
    if (object == nullptr) return;  // nothing seen: no news, the window is kept
    const double time_s = object_.stamp().time_s;
    follow_depth();
    const TrackingOutput& out = tracker_->step(*object);
    std::string& line = status_.write_at(time_s);
    line.assign(to_string(out.status));
    line += ": " + out.reason;
    if (out.turned_to_preferred_angle) line += "; held along circular_grasp_angle_deg (a circular object)";
    if (out.grasp) write_grasp(out, time_s);

    const bool holding = out.status == TrackingStatus::new_grasp || out.status == TrackingStatus::tracked ||
                         out.status == TrackingStatus::recovered_from_window;
    if (holding_ && !holding) ctx.raise(signal::lost, line);
    holding_ = holding;
    if (holding) {
      failures_.succeeded();
    } else {
      failures_.failed(std::string(to_string(out.status)));
    }
  }

 private:
  // The opening limit and the pads at the object's current depth; a depth that is not positive and finite (a
  // bad reconstruction) is ignored: the last limit is kept.
  void follow_depth() {
    if (!search_.follows_depth()) return;
    const double* depth = depth_.get();
    if (depth == nullptr || !std::isfinite(*depth) || *depth <= 0.0 || *depth == applied_depth_m_) return;
    tracker_->set_gripper(search_.gripper_at_depth(*depth));
    applied_depth_m_ = *depth;
  }

  void write_grasp(const TrackingOutput& out, double time_s) {
    grasp::GraspEvaluation evaluation;  // unstable without a translation: not evaluated on this object
    evaluation.feasible = false;
    evaluation.failing = 5;
    if (out.evaluation) evaluation = *out.evaluation;
    grasp::SelectedGrasp& g = grasp_.write_at(time_s);
    grasp::summarize(*out.grasp, evaluation, g);
    g.gripper = tracker_->params().search.evaluation.gripper;  // as seen now: the opening follows the depth
    g.point1 = out.point1;  // the smoothed points; the grasp's own with smoothing=none
    g.point2 = out.point2;
    std::string& text = evaluation_.write_at(time_s);
    text.clear();
    for (const std::string& line : grasp::evaluation_lines(g)) text += (text.empty() ? "" : "; ") + line;
  }

  Input<vision::ObjectDescription>& object_ =
      declare_input<vision::ObjectDescription>("object", "The object of this image of the sequence: contours and moments");
  Input<double>& depth_ = declare_input<double>(
      "depth_m",
      "Distance from the camera to the object (e.g. tracking.stereo_translate's depth_m, fed back with a delay), m; "
      "with max_opening_m it replaces the depth_m parameter",
      Presence::optional);
  Output<grasp::SelectedGrasp>& grasp_ = declare_output<grasp::SelectedGrasp>(
      "grasp",
      "The tracked grasp on this object with its evaluation (unstable: the last grasp, failing); points smoothed "
      "when smoothing is on; absent when the status is none");
  Output<std::string>& evaluation_ = declare_output<std::string>(
      "evaluation", "The grasp's type and evaluation as text (quality, tests failing, α1 α2 β1 β2 γ, opening)");
  Output<std::string>& status_ = declare_output<std::string>(
      "status", "new, tracked, recovered_from_window, unstable or none, then ': ' and a sentence");

  TrackerParams params_;
  grasp::SearchParameterValues search_;
  std::string translation_;
  std::string smoothing_;
  bool hold_circular_ = false;
  double circular_angle_deg_ = 0.0;
  std::unique_ptr<GraspTracker> tracker_;
  double applied_depth_m_ = 0.0;  // the depth the tracker's opening limit was projected at (0: the parameter's)
  bool holding_ = false;  // the last object had a stable grasp: `lost` is raised once per loss
  FailureLog failures_{*this};
};

}  // namespace
}  // namespace agarre::tracking

AGARRE_COMPONENT(agarre::tracking::GraspTrackerComponent, "tracking.grasp_tracker",
                 "Grasp search and tracking along a sequence of objects (thesis §5.4, algorithm 5.2): translated, "
                 "recovered from the tracking window, searched again, or kept as unstable.")
