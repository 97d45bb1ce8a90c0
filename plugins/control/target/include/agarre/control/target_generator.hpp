// The target generator filter (thesis §6.4, algorithm 6.2): where the grasp points must appear
// in both images for the gripper to be in place, the object's bounding box there, and whether
// that target is feasible.
//
//   grasp (both images)  --+
//   object contours      --+--> [TargetGenerator] --> target grasp points (both images)
//   tracking status      --+          ^           --> target bounding boxes, feasibility + reasons
//                          calibration, landmark (parameters)
//
// The rule of §6.4: the target is computed when the tracker reports a new grasp (searched or
// taken from the tracking window), or when a grasp is tracked and no target has been computed
// for it yet; otherwise the last target is held. With no grasp the target is dropped.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "agarre/control/feasibility.hpp"
#include "agarre/control/grasp_aligned_box.hpp"
#include "agarre/control/landmark_segment.hpp"
#include "agarre/control/target_measurement.hpp"
#include "agarre/vision/projection.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::control {

// The grasp tracker's status (§5.4), with the names agarre::tracking::to_string() gives them.
enum class GraspTrackingStatus { none, new_grasp, tracked, recovered_from_window, unstable };
const char* to_string(GraspTrackingStatus status);
// "none", "new", "tracked", "recovered_from_window", "unstable"; nullopt otherwise.
std::optional<GraspTrackingStatus> parse_grasp_tracking_status(std::string_view text);

struct TargetGeneratorInput {
  GraspView view;
  GraspTrackingStatus tracking = GraspTrackingStatus::new_grasp;
};

enum class TargetStatus {
  computed,  // computed this cycle
  held,      // the target computed earlier for the grasp being tracked
  no_grasp,  // the tracker has no grasp: no target
  failed,    // a target was due but could not be computed: see error
};
const char* to_string(TargetStatus status);

// The target in one camera: 3D in its frame and projected.
struct CameraTarget {
  std::array<Eigen::Vector3d, 2> grasp_m{};          // P_g1^c*, P_g2^c*
  std::array<vision::Projection, 2> grasp{};         // p_g1^c*, p_g2^c* (eqs. 6.10-6.11)
  std::array<Eigen::Vector3d, 4> box_m{};            // P_bb1^c* .. P_bb4^c*
  std::array<vision::Projection, 4> box{};           // p_bb_i^c* (eqs. 6.16-6.17)
};

struct TargetGeneratorOutput {
  TargetStatus status = TargetStatus::no_grasp;
  std::string error;  // for failed
  bool has_target = false;  // computed or held
  CameraTarget left;
  CameraTarget right;
  TargetParameters parameters;  // the measured model inputs the target was computed from
  Feasibility feasibility;
};

class TargetGenerator final {
 public:
  // Throws std::invalid_argument when the head is unusable or the landmark cannot be
  // recovered in either camera (the message says why).
  // max_turn_deg: see measure_target_parameters (180: the thesis's base side).
  // observability_margin_px: see observability_test (0: the thesis's test). Throws
  // std::invalid_argument when it is negative or not finite.
  TargetGenerator(vision::StereoHead head, LandmarkImage landmark, double max_turn_deg = 180.0,
                  double observability_margin_px = 0.0);

  const TargetGeneratorOutput& step(const TargetGeneratorInput& input);
  void reset();  // forget the held target

  const LandmarkSegment& landmark(vision::CameraSide side) const {
    return side == vision::CameraSide::left ? left_landmark_ : right_landmark_;
  }
  const TargetGeneratorOutput& output() const { return output_; }

 private:
  void compute(const GraspView& view);

  vision::StereoHead head_;
  LandmarkSegment left_landmark_;
  LandmarkSegment right_landmark_;
  double max_turn_deg_ = 180.0;
  double observability_margin_px_ = 0.0;
  TargetGeneratorOutput output_;
};

}  // namespace agarre::control
