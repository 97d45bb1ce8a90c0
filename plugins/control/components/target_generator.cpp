// control.target_generator: the target generator filter of the grasp execution (thesis §6.4,
// algorithm 6.2). Where the grasp points must appear in both images for the gripper to be in
// place (the target grasp, §6.4.2, placed against the landmark segment learnt off line), the
// object's bounding box there (§6.4.3), and whether that target is feasible (§6.4.4).
//
//                      +--------------------------+
//   left_grasp ------->|                          |--> target       control.Target: s*, Z*, feasibility
//   right_grasp ------>|                          |--> left_points  vector<double> [u1 v1 u2 v2] px
//   left_object ------>| control.target_generator |--> right_points vector<double> [u1 v1 u2 v2] px
//   right_object ----->|                          |--> left_box     vector<double> [u1 v1 ... u4 v4] px
//   tracking_status -->|                          |--> right_box    vector<double> [u1 v1 ... u4 v4] px
//                      |                          |    (NaN for a corner behind a camera)
//                      +--------------------------+--> feasible     bool
//                                                  --> feasibility  string "feasible: ..." / "infeasible: ..."
//                                                  --> status       string "<computed|held|no_grasp|failed>: ..."
// The rule of §6.4: the target is computed when the tracking status says a new grasp was
// selected ("new", "recovered_from_window"), or when a grasp is tracked ("tracked", "unstable")
// and no target has been computed for it yet; otherwise the target computed earlier is held.
// "none" drops it. Without the tracking_status input (unconnected or absent), every grasp counts
// as tracked: the target is computed for the first one and then held. Without a grasp in either
// image and no "none" status, nothing is known this cycle: no outputs, the target is kept.
// The grasps' point1 and point2 are stereo correspondences (tracking.stereo_translate gives
// them so); the objects' external contours give the bounding boxes, needed only when a target
// is computed. The target's points are those of the grasp points in the same order.
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "agarre/control/calibration_choice.hpp"
#include "agarre/control/landmark_file.hpp"
#include "agarre/control/port_types.hpp"
#include "agarre/control/servo_target_from_generator.hpp"
#include "agarre/control/target_generator.hpp"
#include "agarre/failure_log.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/plugin.hpp"
#include "agarre/text/fixed.hpp"
#include "agarre/vision/port_types.hpp"

namespace agarre::control {
namespace {

using text::fixed;

// The status word before the first ':' (the grasp tracker writes "<word>: <sentence>").
std::string_view status_word(std::string_view line) {
  const std::size_t colon = line.find(':');
  std::string_view word = line.substr(0, colon);
  while (!word.empty() && word.front() == ' ') word.remove_prefix(1);
  while (!word.empty() && word.back() == ' ') word.remove_suffix(1);
  return word;
}

std::span<const cv::Point2d> external_contour(const vision::ObjectDescription* object) {
  if (object == nullptr || object->contours.empty()) return {};
  return object->external().points;
}

vision::Pixel pixel(const cv::Point2d& p) { return {p.x, p.y}; }

// (u, v) of each projection; NaN for a point behind the camera, which has no pixel.
void write_pixels(std::vector<double>& out, const vision::Projection* projections, std::size_t count) {
  out.resize(2 * count);
  for (std::size_t i = 0; i < count; ++i) {
    const bool has_pixel = projections[i].has_pixel();
    out[2 * i] = has_pixel ? projections[i].pixel.u_px : std::numeric_limits<double>::quiet_NaN();
    out[2 * i + 1] = has_pixel ? projections[i].pixel.v_px : std::numeric_limits<double>::quiet_NaN();
  }
}

class TargetGeneratorComponent final : public Component {
 public:
  TargetGeneratorComponent() {
    declare_parameter("landmark", landmark_, std::string(),
                      "Landmark file (the landmark segment in both images, docs/control.md), written off line by "
                      "agarre-landmark; required");
    declare_parameter("calibration", calibration_, std::string(),
                      "Stereo head calibration (agarre stereo XML) the landmark and the grasps were seen with; empty: "
                      "the simulated head of sim_stereo_head.xml");
    declare_parameter("max_turn_deg", max_turn_deg_, 180.0,
                      "When the base side nearer to the grasp (algorithm 6.3) would turn the grasp by more than this, "
                      "the other width side is the base (a departure: the four-d.o.f. law cannot follow a half turn); "
                      "180: the thesis")
        .range(90.0, 180.0)
        .units("deg");
    declare_parameter("observability_margin_px", observability_margin_px_, 0.0,
                      "A target bounding box corner may lie this far outside an image and the target still count as "
                      "observable (a departure: the box's corners lie beyond the silhouette unless the object fills "
                      "them); 0: the thesis's test")
        .range(0.0, 1000.0)
        .units("px");
  }

  Status configure() override {
    if (landmark_.empty())
      return Status::refuse(
          "parameter 'landmark' is empty: name the landmark file (write one with agarre-landmark "
          "--left L.png --right R.png --border bottom -o landmark.xml)");
    const CalibrationChoice choice = choose_calibration(calibration_, false);
    if (!choice.calibration) return Status::refuse("parameter 'calibration': " + choice.error);
    const LandmarkRead read = read_landmark_file(landmark_);
    if (!read.ok()) return Status::refuse("parameter 'landmark': " + join_sentences(read.errors));
    try {
      generator_ = std::make_unique<TargetGenerator>(choice.calibration->head, *read.landmark, max_turn_deg_,
                                                     observability_margin_px_);
    } catch (const std::invalid_argument& e) {
      return Status::refuse("parameter 'landmark' ('" + landmark_ + "') with parameter 'calibration' ('" +
                            (calibration_.empty() ? std::string("the simulated head") : calibration_) +
                            "'): " + e.what());
    }
    return Status::success();
  }

  Status start() override {
    generator_->reset();
    computations_ = 0;
    computed_at_cycle_ = 0;
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const grasp::SelectedGrasp* left = left_grasp_.get();
    const grasp::SelectedGrasp* right = right_grasp_.get();
    const std::string* status_line = tracking_status_.get();
    GraspTrackingStatus tracking = GraspTrackingStatus::tracked;  // no status: a tracked grasp
    if (status_line != nullptr) {
      const std::string_view word = status_word(*status_line);
      const auto parsed = parse_grasp_tracking_status(word);
      if (!parsed)
        throw std::runtime_error("input 'tracking_status': '" + *status_line +
                                 "' does not start with a grasp tracker's status (new, tracked, "
                                 "recovered_from_window, unstable or none, then ':')");
      tracking = *parsed;
    }
    const bool have_grasps = left != nullptr && right != nullptr;
    if (!have_grasps && tracking != GraspTrackingStatus::none) return;  // nothing known this cycle

    const double time_s = have_grasps ? left_grasp_.stamp().time_s : ctx.time_s();
    TargetGeneratorInput input;
    input.tracking = have_grasps ? tracking : GraspTrackingStatus::none;
    if (have_grasps) {
      input.view.g1 = {pixel(left->point1), pixel(right->point1)};
      input.view.g2 = {pixel(left->point2), pixel(right->point2)};
      input.view.left_contour = external_contour(left_object_.get());
      input.view.right_contour = external_contour(right_object_.get());
    }
    const TargetGeneratorOutput& out = generator_->step(input);
    std::string& line = status_.write_at(time_s);
    line.assign(to_string(out.status));
    switch (out.status) {
      case TargetStatus::computed:
        ++computations_;
        computed_at_cycle_ = ctx.cycle();
        line += ": for the grasp the tracker reports ";
        line += status_line != nullptr ? to_string(tracking) : "without a status";
        line += " (" + fixed(out.parameters.grasp.grasp_size_m * 1000.0, 1) + " mm wide, " +
                fixed(out.parameters.grasp.landmark_distance_m * 1000.0, 1) + " mm from the base of its box)";
        failures_.succeeded();
        break;
      case TargetStatus::held:
        line += ": the target computed at cycle " + std::to_string(computed_at_cycle_) + " for the " +
                to_string(tracking) + " grasp";
        failures_.succeeded();
        break;
      case TargetStatus::no_grasp:
        line += ": the grasp tracker has no grasp; the target is dropped";
        failures_.succeeded();
        return;
      case TargetStatus::failed:
        line += ": " + out.error;
        if (left_object_.get() == nullptr) line += "; input 'left_object' has no object this cycle";
        if (right_object_.get() == nullptr) line += "; input 'right_object' has no object this cycle";
        failures_.failed(line);
        return;
    }
    write_target(out, time_s);
  }

 private:
  void write_target(const TargetGeneratorOutput& out, double time_s) {
    const std::optional<ServoTarget> servo = servo_target_from(out);
    if (!servo) return;  // has_target is set for computed and held
    GraspTarget& target = target_.write_at(time_s);
    target.servo = *servo;
    target.computation = computations_;
    target.reasons.clear();
    for (const std::string& reason : out.feasibility.reasons)
      target.reasons += (target.reasons.empty() ? "" : "; ") + reason;
    write_pixels(left_points_.write_at(time_s), out.left.grasp.data(), 2);
    write_pixels(right_points_.write_at(time_s), out.right.grasp.data(), 2);
    write_pixels(left_box_.write_at(time_s), out.left.box.data(), 4);
    write_pixels(right_box_.write_at(time_s), out.right.box.data(), 4);
    feasible_.write_at(time_s) = out.feasibility.feasible();
    std::string& feasibility = feasibility_.write_at(time_s);
    if (out.feasibility.feasible()) {
      feasibility = "feasible: the grasp (" + fixed(out.parameters.grasp.grasp_size_m * 1000.0, 1) +
                    " mm) fits the landmark segment (" +
                    fixed(generator_->landmark(vision::CameraSide::left).length_m * 1000.0, 1) +
                    " mm) and the target bounding box is inside both images";
    } else {
      feasibility = "infeasible: " + target.reasons;
    }
  }

  Input<grasp::SelectedGrasp>& left_grasp_ = declare_input<grasp::SelectedGrasp>(
      "left_grasp", "The grasp on the left image (its point1 and point2 are the grasp points p_g1, p_g2)");
  Input<grasp::SelectedGrasp>& right_grasp_ = declare_input<grasp::SelectedGrasp>(
      "right_grasp", "The same grasp on the right image, point1 and point2 matching the left ones");
  Input<vision::ObjectDescription>& left_object_ = declare_input<vision::ObjectDescription>(
      "left_object",
      "The grasped object in the left image: its external contour gives the bounding box (algorithm "
      "6.3); needed when a target is computed",
      Presence::optional);
  Input<vision::ObjectDescription>& right_object_ = declare_input<vision::ObjectDescription>(
      "right_object", "The same object in the right image", Presence::optional);
  Input<std::string>& tracking_status_ = declare_input<std::string>(
      "tracking_status",
      "The grasp tracker's status (tracking.grasp_tracker's 'status': new, tracked, recovered_from_window, unstable "
      "or none, then ': ' and a sentence); unconnected or absent: the grasp counts as tracked",
      Presence::optional);
  Output<GraspTarget>& target_ = declare_output<GraspTarget>(
      "target",
      "The target for control.visual_servo: the target grasp points in both images, their depths and the "
      "feasibility; absent without a target");
  Output<std::vector<double>>& left_points_ = declare_output<std::vector<double>>(
      "left_points", "The target grasp points p_g1*, p_g2* in the left image [u1 v1 u2 v2] (px, eqs. 6.10-6.11)");
  Output<std::vector<double>>& right_points_ = declare_output<std::vector<double>>(
      "right_points", "The target grasp points in the right image [u1 v1 u2 v2] (px)");
  Output<std::vector<double>>& left_box_ = declare_output<std::vector<double>>(
      "left_box",
      "The target bounding box's corners p_bb1* .. p_bb4* in the left image [u1 v1 ... u4 v4] (px, eqs. "
      "6.16-6.17)");
  Output<std::vector<double>>& right_box_ = declare_output<std::vector<double>>(
      "right_box", "The target bounding box's corners in the right image [u1 v1 ... u4 v4] (px)");
  Output<bool>& feasible_ =
      declare_output<bool>("feasible", "Whether the target passes the grasp-size and observability tests (§6.4.4)");
  Output<std::string>& feasibility_ = declare_output<std::string>(
      "feasibility", "feasible or infeasible, then ': ' and why (one sentence per failed test, '; ' between them)");
  Output<std::string>& status_ = declare_output<std::string>(
      "status", "computed, held, no_grasp or failed, then ': ' and a sentence; absent when nothing is known");

  std::string landmark_;
  std::string calibration_;
  std::unique_ptr<TargetGenerator> generator_;
  double max_turn_deg_ = 180.0;
  double observability_margin_px_ = 0.0;
  std::uint64_t computations_ = 0;       // targets computed since start(): the target's `computation`
  std::uint64_t computed_at_cycle_ = 0;  // the cycle of the last computation
  FailureLog failures_{*this};
};

}  // namespace
}  // namespace agarre::control

AGARRE_COMPONENT(agarre::control::TargetGeneratorComponent, "control.target_generator",
                 "Target generator of the grasp execution (thesis §6.4): the target grasp points and bounding box in "
                 "both images from the grasp, the object and the landmark segment, with their feasibility.")
