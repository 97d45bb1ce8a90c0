// The `translation` parameter shared by the tracking components: which grasp translation of
// thesis §5.3 carries a grasp from one object description to the next.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agarre/tracking/bspline_translator.hpp"
#include "agarre/tracking/grasp_translator.hpp"
#include "agarre/tracking/homography_translator.hpp"
#include "agarre/tracking/moments_translator.hpp"

namespace agarre::tracking {

inline const std::vector<std::string>& translation_names() {
  static const std::vector<std::string> names = {"moments", "homography", "bspline"};
  return names;
}

inline constexpr const char* kTranslationDoc =
    "Grasp translation: moments (location relative to the centroid and minimum-inertia axis, §5.3.2; "
    "translation, rotation, scale), homography (matched curvature peaks, §5.3.3; a plane seen from a "
    "moving camera) or bspline (RRP coordinates on a B-spline carried rigidly onto the new contour, "
    "§4.4, §5.3.1; translation, rotation, scale)";

// `name` is one of translation_names() (the parameter's one_of has checked it).
inline std::unique_ptr<GraspTranslator> make_translator(const std::string& name) {
  if (name == "homography") return std::make_unique<HomographyTranslator>();
  if (name == "bspline") return std::make_unique<BSplineTranslator>();
  return std::make_unique<MomentsTranslator>();
}

}  // namespace agarre::tracking
