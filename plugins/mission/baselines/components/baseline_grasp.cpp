// baseline.grasp: a baseline grasp on each object, in place of tracking.grasp_tracker in the grasp
// approach (behaviors/grasp_approach_baseline.xml): the same input, the same grasp.Grasp output
// and a status in the tracker's words, so the stereo translation, the target generator and the
// control law run unchanged. A baseline has no tracking of its own: it chooses again on every
// image, keeps the points in the previous order, smooths them like the tracker does, and says
// "new" when the choice jumps (the generator then computes a new target).
//
//   object -->+----------------+--> grasp    the baseline's grasp, thesis evaluation attached
//             | baseline.grasp |--> status   new | tracked | none, ': ' and a sentence
//             +----------------+
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "agarre/baselines/baseline_grasps.hpp"
#include "agarre/baselines/baseline_selection.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/plugin.hpp"
#include "agarre/vision/port_types.hpp"

namespace agarre::baselines {
namespace {

class BaselineGrasp final : public Component {
 public:
  BaselineGrasp() {
    declare_parameter("method", method_, std::string("naive"),
                      "naive (across the minimum-inertia axis at the centroid) or antipodal (force-closure sampler)")
        .one_of({"naive", "antipodal"});
    declare_parameter("friction", antipodal_.friction, 0.4, "antipodal: friction coefficient mu of the cones (half-angle atan mu)")
        .range(0.01, 5.0);
    declare_parameter("samples", antipodal_.samples, 120, "antipodal: contour points sampled; every pair is tried")
        .range(4, 2000)
        .units("points");
    declare_parameter("max_turn_deg", antipodal_.max_turn_deg, 20.0,
                      "antipodal: largest turn of the contour over the k points either side of a contact (no corners)")
        .range(0.0, 180.0)
        .units("deg");
    declare_parameter("centroid_weight", antipodal_.centroid_weight, 1.0,
                      "antipodal: weight of the grasp line's distance to the centroid (over sqrt(area)) in the score")
        .range(0.0, 1000.0);
    declare_parameter("opening_weight", antipodal_.opening_weight, 0.2,
                      "antipodal: weight of the opening (over sqrt(area)) in the score: the narrower way wins a tie")
        .range(0.0, 1000.0);
    declare_parameter("stickiness", antipodal_.stickiness, 3.0,
                      "antipodal: weight of the distance to the previous image's contacts (over sqrt(area)) in the score")
        .range(0.0, 1000.0);
    declare_parameter("smoothing_weight", smoothing_weight_, 0.5,
                      "Exponential smoothing of the points: weight of the new point (1: none)")
        .range(1e-6, 1.0);
    declare_parameter("jump_px", jump_px_, 15.0, "A choice whose points move more than this from the last ones is a new grasp")
        .range(0.0, 1e6)
        .units("px");
    declare_parameter("finger_width_px", evaluation_.gripper.finger_width_px, 10.0, "Fingertip width projected on the image")
        .range(0.1, 10000.0)
        .units("px");
    declare_parameter("min_opening_px", evaluation_.gripper.min_opening_px, 0.0, "Smallest distance between the contacts")
        .range(0.0, 1e6)
        .units("px");
    declare_parameter("max_opening_px", max_opening_px_, 1000.0,
                      "Largest distance between the contacts on the first image of a visit; later images scale it with "
                      "the object's size in the image (sqrt of its area), as the camera comes nearer")
        .range(0.0, 1e6)
        .units("px");
  }

  Status configure() override {
    evaluation_.gripper.max_opening_px = max_opening_px_;
    antipodal_.gripper = evaluation_.gripper;
    try {
      grasp::validate(evaluation_);
    } catch (const std::invalid_argument& e) {
      return Status::refuse(e.what());
    }
    previous_.reset();
    first_size_px_.reset();
    last_cycle_.reset();
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    // A sequencer steps the approach only in its state: a step that does not follow the last
    // one begins a new visit, seen from another place.
    if (!last_cycle_ || ctx.cycle() != *last_cycle_ + 1) {
      previous_.reset();
      first_size_px_.reset();
    }
    last_cycle_ = ctx.cycle();
    const vision::ObjectDescription* object = object_.get();
    if (object == nullptr) return;  // no news
    const double time_s = object_.stamp().time_s;
    // The opening is a length on the object: its limit in pixels grows as the object does.
    const double size_px = std::sqrt(std::max(object->moments.area_px2, 1.0));
    if (!first_size_px_) first_size_px_ = size_px;
    evaluation_.gripper.max_opening_px = max_opening_px_ * size_px / *first_size_px_;
    antipodal_.gripper = evaluation_.gripper;
    const BaselineResult found = method_ == "naive" ? naive_grasp(*object, evaluation_.gripper)
                                                    : antipodal_grasp(*object, antipodal_, previous_ ? &*previous_ : nullptr);
    std::string why = found.reason;
    std::optional<grasp::SelectedGrasp> selected;
    ContactPair pair;
    if (found.pair) {
      pair = *found.pair;
      if (previous_) {
        order_like(pair, previous_->first, previous_->second);
      } else {
        // A new choice is ordered like the naive grasp's (point 1 to point 2 along the
        // maximum-inertia axis): the order decides which way the law turns the gripper.
        const cv::Point2d d = pair.point2 - pair.point1;
        if (d.dot(object->moments.max_inertia_axis) < 0.0) order_like(pair, pair.point2, pair.point1);
      }
      selected = describe_pair(*object, pair, evaluation_, why);
    }
    if (!selected) {
      status_.write_at(time_s) = "none: " + method_ + " baseline: " + why;
      previous_.reset();
      return;
    }
    const bool fresh = !previous_ || std::hypot(pair.point1.x - previous_->first.x, pair.point1.y - previous_->first.y) > jump_px_ ||
                       std::hypot(pair.point2.x - previous_->second.x, pair.point2.y - previous_->second.y) > jump_px_;
    if (fresh) {
      smoothed_ = {pair.point1, pair.point2};
    } else {
      smoothed_.first = smoothing_weight_ * pair.point1 + (1.0 - smoothing_weight_) * smoothed_.first;
      smoothed_.second = smoothing_weight_ * pair.point2 + (1.0 - smoothing_weight_) * smoothed_.second;
    }
    previous_ = std::make_pair(pair.point1, pair.point2);
    selected->point1 = smoothed_.first;
    selected->point2 = smoothed_.second;
    grasp_.write_at(time_s) = *selected;
    status_.write_at(time_s) = std::string(fresh ? "new" : "tracked") + ": " + method_ + " baseline, " + why;
  }

 private:
  Input<vision::ObjectDescription>& object_ =
      declare_input<vision::ObjectDescription>("object", "The object of this image: contours with holes, and moments");
  Output<grasp::SelectedGrasp>& grasp_ =
      declare_output<grasp::SelectedGrasp>("grasp", "The baseline's grasp on this object with the thesis's evaluation; absent when none");
  Output<std::string>& status_ =
      declare_output<std::string>("status", "new, tracked or none (the grasp tracker's words), then ': ' and a sentence");

  std::string method_;
  AntipodalParams antipodal_;
  grasp::EvaluationParams evaluation_;
  double smoothing_weight_ = 0.5;
  double jump_px_ = 15.0;
  double max_opening_px_ = 1000.0;
  std::optional<std::uint64_t> last_cycle_;
  std::optional<double> first_size_px_;  // sqrt(area) on the first image of the visit
  std::optional<std::pair<cv::Point2d, cv::Point2d>> previous_;  // the raw contacts chosen last
  std::pair<cv::Point2d, cv::Point2d> smoothed_;
};

}  // namespace
}  // namespace agarre::baselines

AGARRE_COMPONENT(agarre::baselines::BaselineGrasp, "baseline.grasp",
                 "A baseline grasp on each object (naive: across the minimum-inertia axis at the centroid; antipodal: "
                 "force-closure sampler), behind the grasp tracker's ports, for the grasp campaign.")
