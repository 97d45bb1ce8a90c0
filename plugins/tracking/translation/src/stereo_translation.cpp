#include "agarre/tracking/stereo_translation.hpp"

namespace agarre::tracking {

namespace {

vision::Reconstruction reconstruct_pair(const vision::StereoHead& head, vision::CameraSide reference_side,
                                        cv::Point2d reference, cv::Point2d other, vision::CameraSide frame) {
  const vision::Pixel a{reference.x, reference.y}, b{other.x, other.y};
  return reference_side == vision::CameraSide::left ? vision::reconstruct(head, a, b, frame)
                                                    : vision::reconstruct(head, b, a, frame);
}

}  // namespace

StereoGrasp translate_stereo(GraspTranslator& translator, const vision::StereoHead& head,
                             vision::CameraSide reference_side, const grasp::GraspDescription& reference,
                             const vision::ObjectDescription& other_object, vision::CameraSide frame) {
  StereoGrasp stereo;
  stereo.other = translator.translate(reference, other_object);
  if (!stereo.other.ok()) return stereo;
  const grasp::GraspDescription& other = *stereo.other.grasp;
  stereo.point1 = reconstruct_pair(head, reference_side, reference.point1(), other.point1(), frame);
  stereo.point2 = reconstruct_pair(head, reference_side, reference.point2(), other.point2(), frame);
  return stereo;
}

}  // namespace agarre::tracking
