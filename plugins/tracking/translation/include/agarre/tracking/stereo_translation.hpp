// External grasp tracking (thesis §5.3, §5.4, table 5.13): the grasp tracked in one image of the
// stereo pair translated to the object seen in the other image, and the 3D grasp points
// reconstructed from the two (eqs. 4.6-4.8).
#pragma once

#include "agarre/tracking/grasp_translator.hpp"
#include "agarre/vision/reconstruction.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::tracking {

struct StereoGrasp {
  TranslationResult other;  // the grasp on the other image's object
  // Of point 1 and point 2 from the reference and translated pixels; set when other.ok().
  vision::Reconstruction point1, point2;
};

struct StereoOptions {
  // The disparity check (disparity_transfer.hpp): the reference points shifted by the disparity
  // of the two centroids and put on the nearest contour points of the same edges, at most this
  // far from the shifted points; 0: off. A translation whose points are within
  // kDisparityAgreementPx of those is kept as it is; one that failed or disagrees is replaced,
  // with a note. With no such points, the translation is left as it is.
  double disparity_max_shift_px = 0.0;
};
inline constexpr double kDisparityAgreementPx = 2.0;

// `reference` is the grasp on the `reference_side` image; `other_object` the object in the other
// image. The 3D points are in the frame of camera `frame`. The head must be usable.
StereoGrasp translate_stereo(GraspTranslator& translator, const vision::StereoHead& head,
                             vision::CameraSide reference_side, const grasp::GraspDescription& reference,
                             const vision::ObjectDescription& other_object,
                             vision::CameraSide frame = vision::CameraSide::left, const StereoOptions& options = {});

}  // namespace agarre::tracking
