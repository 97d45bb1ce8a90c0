// The approach's closed loop on one stereo frame, as the grasp mission runs it (thesis figure
// 3.6): primary perception of both images, grasp search on a new object or tracking of the last
// grasp (algorithm 5.2, B-spline translation), the left grasp translated to the right object and
// reconstructed (§5.3), the target generator (§6.4) and one control-law step (§6.5). The
// algorithms are called directly, without the framework, so that the times are theirs (CPU
// time of the thread, so that other processes on the machine do not inflate them).
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "agarre/control/control_law.hpp"
#include "agarre/control/target_generator.hpp"
#include "agarre/tracking/grasp_tracker.hpp"
#include "agarre/tracking/spline_cache.hpp"
#include "agarre/vision/histogram_valley_binarizer.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/stereo_calibration.hpp"

namespace agarre::bench {

enum class LoopStage { left_perception, right_perception, tracking, stereo, target, law };
inline constexpr int kLoopStages = 6;
const char* to_string(LoopStage stage);

struct FrameOutcome {
  std::array<double, kLoopStages> stage_ms{};  // CPU time of each stage (this thread)
  double total_ms = 0.0;
  int left_contour_points = 0;   // all contours of the selected left object
  bool perceived = false;        // an object in both images
  bool searched = false;         // the tracker searched a grasp this frame
  bool tracked = false;          // the tracker has a grasp
  bool stereo_ok = false;        // the grasp translated to the right object and reconstructed
  bool has_target = false;
  std::string failure;           // the first stage that gave nothing, and why
};

// The primary perception's algorithms and buffers. A task builds its perception components once
// and they keep their buffers from one approach to the next, so the benchmark keeps one for all
// the silhouettes: a fresh one made the first frame of every silhouette pay its buffers' first
// use (1.5-3 ms of left perception on a third of the first frames, 0.3 ms once warm).
struct LoopPerception {
  LoopPerception();
  vision::HistogramValleyBinarizer binarizer;
  vision::ObjectExtractor extractor;
  cv::Mat binary;
  vision::ObjectList objects;
};

class StereoLoop {
 public:
  // `calibration` is the stereo head (its configuration feeds the law); `landmark` the file of
  // the fingers' segment (plugins/control/data/sim_grasp_landmark.xml). `perception` must
  // outlive the loop; one approach (one loop) uses it at a time.
  StereoLoop(const vision::StereoCalibration& calibration, const std::filesystem::path& landmark,
             LoopPerception& perception);

  FrameOutcome step(const cv::Mat& left, const cv::Mat& right);

 private:
  std::optional<vision::ObjectDescription> perceive(vision::CameraSide side, const cv::Mat& image);

  vision::StereoCalibration calibration_;
  LoopPerception& perception_;
  // Shared by the two translators, as the tracking plugin's components share theirs.
  std::shared_ptr<tracking::SplineCache> spline_cache_;
  tracking::GraspTracker tracker_;
  std::unique_ptr<tracking::GraspTranslator> stereo_translator_;
  control::TargetGenerator generator_;
  control::ControlLaw law_;
  std::array<std::optional<cv::Point2d>, 2> last_centroid_;
};

}  // namespace agarre::bench
