#include "agarre/control/target_generator.hpp"

#include <cmath>
#include <stdexcept>

#include "agarre/control/target_bounding_box.hpp"
#include "agarre/control/target_grasp.hpp"

namespace agarre::control {

const char* to_string(GraspTrackingStatus status) {
  switch (status) {
    case GraspTrackingStatus::none:
      return "none";
    case GraspTrackingStatus::new_grasp:
      return "new";
    case GraspTrackingStatus::tracked:
      return "tracked";
    case GraspTrackingStatus::recovered_from_window:
      return "recovered_from_window";
    case GraspTrackingStatus::unstable:
      return "unstable";
  }
  return "unknown";
}

std::optional<GraspTrackingStatus> parse_grasp_tracking_status(std::string_view text) {
  for (const GraspTrackingStatus s : {GraspTrackingStatus::none, GraspTrackingStatus::new_grasp,
                                      GraspTrackingStatus::tracked, GraspTrackingStatus::recovered_from_window,
                                      GraspTrackingStatus::unstable}) {
    if (text == to_string(s)) return s;
  }
  return std::nullopt;
}

const char* to_string(TargetStatus status) {
  switch (status) {
    case TargetStatus::computed:
      return "computed";
    case TargetStatus::held:
      return "held";
    case TargetStatus::no_grasp:
      return "no_grasp";
    case TargetStatus::failed:
      return "failed";
  }
  return "unknown";
}

namespace {

LandmarkSegment recovered(const vision::StereoHead& head, const LandmarkImage& landmark, vision::CameraSide side) {
  if (const auto problems = head.problems(); !problems.empty()) {
    throw std::invalid_argument("target generator: unusable stereo head: " + problems.front());
  }
  LandmarkRecovery r = recover_landmark(head, landmark, side);
  if (!r.segment) {
    throw std::invalid_argument(std::string("target generator: the landmark cannot be recovered in the ") +
                                vision::to_string(side) + " camera: " + r.error);
  }
  return *r.segment;
}

CameraTarget target_in(const vision::CameraIntrinsics& camera, const LandmarkSegment& landmark,
                       const TargetParameters& p) {
  CameraTarget t;
  const TargetGraspPoints grasp = target_grasp(landmark, p.grasp);
  t.grasp_m = {grasp.g1_m, grasp.g2_m};
  t.box_m = target_bounding_box(landmark, p.box);
  for (std::size_t i = 0; i < 2; ++i) t.grasp[i] = vision::project(camera, t.grasp_m[i]);  // eqs. 6.10-6.11
  for (std::size_t i = 0; i < 4; ++i) t.box[i] = vision::project(camera, t.box_m[i]);      // eqs. 6.16-6.17
  return t;
}

}  // namespace

TargetGenerator::TargetGenerator(vision::StereoHead head, LandmarkImage landmark, double max_turn_deg,
                                 double observability_margin_px)
    : head_(std::move(head)),
      left_landmark_(recovered(head_, landmark, vision::CameraSide::left)),
      right_landmark_(recovered(head_, landmark, vision::CameraSide::right)),
      max_turn_deg_(max_turn_deg),
      observability_margin_px_(observability_margin_px) {
  if (!(max_turn_deg >= 90.0 && max_turn_deg <= 180.0))
    throw std::invalid_argument("max_turn_deg must be in [90, 180] degrees, got " + std::to_string(max_turn_deg));
  if (!(observability_margin_px >= 0.0 && std::isfinite(observability_margin_px)))
    throw std::invalid_argument("observability_margin_px must be >= 0 px, got " + std::to_string(observability_margin_px));
}

void TargetGenerator::reset() { output_ = TargetGeneratorOutput{}; }

void TargetGenerator::compute(const GraspView& view) {
  TargetMeasurement m = measure_target_parameters(head_, view, left_landmark_, max_turn_deg_);  // algorithms 6.3, 6.4
  if (!m.parameters) {
    output_ = TargetGeneratorOutput{};
    output_.status = TargetStatus::failed;
    output_.error = m.error;
    return;
  }
  output_.status = TargetStatus::computed;
  output_.error.clear();
  output_.has_target = true;
  output_.parameters = *m.parameters;
  output_.left = target_in(head_.left, left_landmark_, output_.parameters);
  output_.right = target_in(head_.right, right_landmark_, output_.parameters);
  Feasibility& f = output_.feasibility;  // §6.4.4
  f.reasons.clear();
  f.grasp_size_ok = grasp_size_test(output_.parameters.grasp.grasp_size_m, left_landmark_.length_m, f.reasons);
  f.observable = observability_test(output_.left.box, output_.right.box, head_, f.reasons, observability_margin_px_);
}

const TargetGeneratorOutput& TargetGenerator::step(const TargetGeneratorInput& input) {
  switch (input.tracking) {
    case GraspTrackingStatus::none:
      reset();  // the grasp is gone, and with it the target computed for it
      output_.status = TargetStatus::no_grasp;
      break;
    case GraspTrackingStatus::new_grasp:
    case GraspTrackingStatus::recovered_from_window:
      compute(input.view);
      break;
    case GraspTrackingStatus::tracked:
    case GraspTrackingStatus::unstable:
      if (output_.has_target) {
        output_.status = TargetStatus::held;
      } else {
        compute(input.view);  // tracked, but no target computed for it yet
      }
      break;
  }
  return output_;
}

}  // namespace agarre::control
