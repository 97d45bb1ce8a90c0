// The steps every translation shares (moments, homography, B-spline): the check of the new
// object, and the last step: carried points -> points on the new contour -> the grasp
// description on the new object.
#pragma once

#include "agarre/tracking/contour_snapping.hpp"
#include "agarre/tracking/grasp_translator.hpp"

namespace agarre::tracking {

inline void finish_translation(const grasp::GraspDescription& grasp, const vision::ObjectDescription& object,
                               TranslationResult& result) {
  const auto snapped = snap_grasp_line(object, result.mapped1, result.mapped2);
  if (snapped) result.grasp = grasp::GraspDescription::from_location(object, grasp.gripper(), snapped->first, snapped->second);
  if (!result.grasp) {
    result.status = TranslationStatus::off_contour;
    result.reason = "the carried grasp line gives no two distinct usable points on the new object's contour";
    return;
  }
  result.status = TranslationStatus::ok;
}

inline bool usable_object(const vision::ObjectDescription& object, TranslationResult& result) {
  if (!object.contours.empty() && !object.external().points.empty() && object.moments.area_px2 > 0.0) return true;
  result.status = TranslationStatus::empty_object;
  result.reason = "the new object has no contour or no area";
  return false;
}

}  // namespace agarre::tracking
