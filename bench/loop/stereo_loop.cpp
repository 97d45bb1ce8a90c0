#include "stereo_loop.hpp"

#include <ctime>
#include <stdexcept>

#include "agarre/control/landmark_file.hpp"
#include "agarre/control/servo_target_from_generator.hpp"
#include "agarre/grasp/gripper.hpp"
#include "agarre/tracking/bspline_translator.hpp"
#include "agarre/tracking/stereo_translation.hpp"

namespace agarre::bench {

namespace {

// The CPU time of this thread, not the wall: on a shared machine a preemption would otherwise
// land in whichever stage was running (the stages use one thread).
struct ThreadClock {
  using time_point = double;  // ms
  static time_point now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
  }
};
using Clock = ThreadClock;
double ms_since(Clock::time_point start) { return Clock::now() - start; }

// The grasp mission's values (tasks/grasp_mission.xml, behaviors/grasp_approach.xml).
constexpr double kMinObjectAreaPx = 400.0;
constexpr double kFingerWidthM = 0.015;
constexpr double kMaxOpeningM = 0.09;
constexpr double kStartDepthM = 0.37;
constexpr double kMaxTurnDeg = 135.0;

double focal_px(const vision::StereoHead& head) { return head.left.fx_px(); }

grasp::GripperModel gripper_at(const vision::StereoHead& head, double depth_m) {
  grasp::GripperModel gripper;
  gripper.finger_width_px = grasp::projected_width_px(kFingerWidthM, depth_m, focal_px(head));
  gripper.max_opening_px = grasp::projected_width_px(kMaxOpeningM, depth_m, focal_px(head));
  return gripper;
}

tracking::TrackerParams tracker_params(const vision::StereoHead& head) {
  tracking::TrackerParams params;
  params.search.evaluation.gripper = gripper_at(head, kStartDepthM);
  params.evaluation_tolerance = 1;
  params.window_size = 10;
  params.filter.mode = tracking::PointFilterMode::exponential;
  return params;
}

control::LandmarkImage landmark_of(const std::filesystem::path& file) {
  control::LandmarkRead read = control::read_landmark_file(file);
  if (!read.ok()) throw std::runtime_error(read.errors.empty() ? file.string() : read.errors.front());
  return *read.landmark;
}

control::ControlLawParams law_params() {
  control::ControlLawParams params;
  params.gain = 1.0;
  return params;
}

control::GraspTrackingStatus generator_status(tracking::TrackingStatus status) {
  switch (status) {
    case tracking::TrackingStatus::none: return control::GraspTrackingStatus::none;
    case tracking::TrackingStatus::new_grasp: return control::GraspTrackingStatus::new_grasp;
    case tracking::TrackingStatus::tracked: return control::GraspTrackingStatus::tracked;
    case tracking::TrackingStatus::recovered_from_window: return control::GraspTrackingStatus::recovered_from_window;
    case tracking::TrackingStatus::unstable: return control::GraspTrackingStatus::unstable;
  }
  return control::GraspTrackingStatus::none;
}

control::StereoPixel stereo_pixel(cv::Point2d left, cv::Point2d right) {
  return {{left.x, left.y}, {right.x, right.y}};
}

}  // namespace

const char* to_string(LoopStage stage) {
  switch (stage) {
    case LoopStage::left_perception: return "left_perception";
    case LoopStage::right_perception: return "right_perception";
    case LoopStage::tracking: return "tracking";
    case LoopStage::stereo: return "stereo";
    case LoopStage::target: return "target";
    case LoopStage::law: return "law";
  }
  return "?";
}

LoopPerception::LoopPerception()
    : binarizer({}, vision::Polarity::light_objects), extractor([] {
        vision::ExtractionParams params;
        params.min_object_area_px = kMinObjectAreaPx;
        return params;
      }()) {}

StereoLoop::StereoLoop(const vision::StereoCalibration& calibration, const std::filesystem::path& landmark,
                       LoopPerception& perception)
    : calibration_(calibration),
      perception_(perception),
      spline_cache_(std::make_shared<tracking::SplineCache>(tracking::BSplineTranslationParams{}.cached_splines)),
      tracker_(tracker_params(calibration.head),
               std::make_unique<tracking::BSplineTranslator>(tracking::BSplineTranslationParams{}, spline_cache_)),
      stereo_translator_(std::make_unique<tracking::BSplineTranslator>(tracking::BSplineTranslationParams{}, spline_cache_)),
      generator_(calibration.head, landmark_of(landmark), kMaxTurnDeg),
      law_(calibration, law_params()) {}

// The object nearest to where it was last seen (the first time: the largest), as the mission's
// selection does with criterion "closest".
std::optional<vision::ObjectDescription> StereoLoop::perceive(vision::CameraSide side, const cv::Mat& image) {
  if (!perception_.binarizer.binarize(image, perception_.binary).ok) return std::nullopt;
  if (!perception_.extractor.extract(perception_.binary, perception_.objects).ok) return std::nullopt;
  std::optional<cv::Point2d>& last = last_centroid_[side == vision::CameraSide::left ? 0 : 1];
  const vision::ObjectDescription* chosen = nullptr;
  for (const vision::ObjectDescription& object : perception_.objects.objects) {
    if (!chosen) {
      chosen = &object;
      continue;
    }
    const bool better = last ? cv::norm(object.moments.centroid - *last) < cv::norm(chosen->moments.centroid - *last)
                             : object.moments.area_px2 > chosen->moments.area_px2;
    if (better) chosen = &object;
  }
  if (!chosen) return std::nullopt;
  last = chosen->moments.centroid;
  return *chosen;
}

FrameOutcome StereoLoop::step(const cv::Mat& left, const cv::Mat& right) {
  FrameOutcome out;
  const auto stage_start = Clock::now();
  auto start = stage_start;
  const auto lap = [&](LoopStage stage) {
    out.stage_ms[static_cast<std::size_t>(stage)] = ms_since(start);
    start = Clock::now();
  };
  const auto left_object = perceive(vision::CameraSide::left, left);
  lap(LoopStage::left_perception);
  const auto right_object = perceive(vision::CameraSide::right, right);
  lap(LoopStage::right_perception);
  const auto finish = [&](std::string failure) {
    out.failure = std::move(failure);
    out.total_ms = ms_since(stage_start);
    return out;
  };
  if (!left_object || !right_object) return finish("perception: no object in both images");
  out.perceived = true;
  for (const vision::Contour& contour : left_object->contours) out.left_contour_points += contour.point_count();

  const tracking::TrackingOutput& tracked = tracker_.step(*left_object);
  lap(LoopStage::tracking);
  out.searched = tracked.searched;
  if (!tracked.grasp) return finish("tracking: " + tracked.reason);
  out.tracked = true;

  const tracking::StereoGrasp stereo =
      tracking::translate_stereo(*stereo_translator_, calibration_.head, vision::CameraSide::left, *tracked.grasp,
                                 *right_object, vision::CameraSide::left, {15.0});
  lap(LoopStage::stereo);
  if (!stereo.other.ok() || !stereo.point1.ok() || !stereo.point2.ok())
    return finish("stereo: " + stereo.other.reason);
  out.stereo_ok = true;
  // The gripper's opening follows the object's depth, as the tracker component's depth_m input.
  tracker_.set_gripper(gripper_at(calibration_.head, 0.5 * (stereo.point1.point_m.z() + stereo.point2.point_m.z())));

  const grasp::GraspDescription& right_grasp = *stereo.other.grasp;
  control::TargetGeneratorInput input;
  input.view.g1 = stereo_pixel(tracked.grasp->point1(), right_grasp.point1());
  input.view.g2 = stereo_pixel(tracked.grasp->point2(), right_grasp.point2());
  input.view.left_contour = left_object->external().points;
  input.view.right_contour = right_object->external().points;
  input.tracking = generator_status(tracked.status);
  const control::TargetGeneratorOutput& target = generator_.step(input);
  lap(LoopStage::target);
  out.has_target = target.has_target;
  if (!target.has_target) return finish("target: " + target.error);

  const auto servo_target = control::servo_target_from(target);
  if (servo_target) law_.step(control::ServoFeatures::grasp(input.view.g1, input.view.g2), *servo_target);
  lap(LoopStage::law);
  out.total_ms = ms_since(stage_start);
  return out;
}

}  // namespace agarre::bench
