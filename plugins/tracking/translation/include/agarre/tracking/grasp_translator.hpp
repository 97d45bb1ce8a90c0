// Translation of a grasp between object descriptions (thesis §5.3): the grasp computed on one
// object applied to another observation of it, with all its representations updated.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/grasp/grasp_description.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::tracking {

enum class TranslationStatus {
  ok,
  empty_object,       // the new object has no contour or no area
  axes_undefined,     // moments: an object is (nearly) isotropic, its inertia axes mean nothing
  too_few_corners,    // homography: fewer curvature peaks than needed on the grasp's contour
  homography_failed,  // homography: the matches give no usable homography
  off_contour,        // the carried grasp line gives no two distinct points on the new object
  spline_failed,      // B-spline: no spline could be set up on the old contour or fitted to the new one
};

std::string_view to_string(TranslationStatus status);

struct TranslationResult {
  TranslationStatus status = TranslationStatus::empty_object;
  std::string reason;  // a sentence; empty when ok
  std::string note;    // how an ambiguity was resolved, when it was (a sentence), else empty
  std::optional<grasp::GraspDescription> grasp;  // on the new object, when ok
  // The grasp points carried to the new image, before being put on its contour.
  cv::Point2d mapped1, mapped2;
  // Homography only: the point matches it was computed from (old image, new image).
  std::vector<std::pair<cv::Point2d, cv::Point2d>> correspondences;
  bool ok() const { return status == TranslationStatus::ok; }
};

// `grasp.object()` is the object the grasp was computed on. Implementations reuse buffers:
// one translator per thread.
class GraspTranslator {
 public:
  virtual ~GraspTranslator() = default;
  virtual std::string_view name() const = 0;
  virtual TranslationResult translate(const grasp::GraspDescription& grasp, const vision::ObjectDescription& object) = 0;
};

}  // namespace agarre::tracking
