#include "agarre/tracking/stereo_translation.hpp"

#include <cmath>
#include <string>

#include "agarre/tracking/disparity_transfer.hpp"

namespace agarre::tracking {

namespace {

vision::Reconstruction reconstruct_pair(const vision::StereoHead& head, vision::CameraSide reference_side,
                                        cv::Point2d reference, cv::Point2d other, vision::CameraSide frame) {
  const vision::Pixel a{reference.x, reference.y}, b{other.x, other.y};
  return reference_side == vision::CameraSide::left ? vision::reconstruct(head, a, b, frame)
                                                    : vision::reconstruct(head, b, a, frame);
}

double distance(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }

// StereoOptions::disparity_max_shift_px: the translation checked against, or replaced by, the
// reference points carried by the centroids' disparity.
void check_by_disparity(const GraspTranslator& translator, const grasp::GraspDescription& reference,
                        const vision::ObjectDescription& other_object, double max_shift_px, TranslationResult& result) {
  const auto locations = disparity_locations(reference, other_object, max_shift_px);
  if (!locations) return;
  const auto carried =
      grasp::GraspDescription::from_location(other_object, reference.gripper(), locations->first, locations->second);
  if (!carried) return;
  std::string why;
  if (result.ok()) {
    const double off = std::max(distance(result.grasp->point1(), carried->point1()),
                                distance(result.grasp->point2(), carried->point2()));
    if (off <= kDisparityAgreementPx) return;
    why = "its points were " + std::to_string(static_cast<int>(std::lround(off))) + " px from them";
  } else {
    why = std::string(to_string(result.status)) + ": " + result.reason;
  }
  const cv::Point2d shift = other_object.moments.centroid - reference.object().moments.centroid;
  result.status = TranslationStatus::ok;
  result.reason.clear();
  result.grasp = *carried;
  result.mapped1 = reference.point1() + shift;
  result.mapped2 = reference.point2() + shift;
  result.note = "carried by the centroids' disparity (" + std::string(translator.name()) + ": " + why + ")";
}

}  // namespace

StereoGrasp translate_stereo(GraspTranslator& translator, const vision::StereoHead& head,
                             vision::CameraSide reference_side, const grasp::GraspDescription& reference,
                             const vision::ObjectDescription& other_object, vision::CameraSide frame,
                             const StereoOptions& options) {
  StereoGrasp stereo;
  stereo.other = translator.translate(reference, other_object);
  if (options.disparity_max_shift_px > 0.0)
    check_by_disparity(translator, reference, other_object, options.disparity_max_shift_px, stereo.other);
  if (!stereo.other.ok()) return stereo;
  const grasp::GraspDescription& other = *stereo.other.grasp;
  stereo.point1 = reconstruct_pair(head, reference_side, reference.point1(), other.point1(), frame);
  stereo.point2 = reconstruct_pair(head, reference_side, reference.point2(), other.point2(), frame);
  return stereo;
}

}  // namespace agarre::tracking
