// The `translation` parameter shared by the tracking components: which grasp translation of
// thesis §5.3 carries a grasp from one object description to the next.
#pragma once

#include <memory>
#include <mutex>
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

// The spline cache of the B-spline translators of this plugin's components: the grasp tracker
// translates from the left object the stereo translation has fitted a spline to the cycle
// before, so each contour is set up once, not once per component. They all use the default
// parameters, as a shared cache requires (spline_cache.hpp). Kept while a translator uses it.
inline std::shared_ptr<SplineCache> shared_spline_cache() {
  static std::mutex mutex;
  static std::weak_ptr<SplineCache> shared;
  const std::lock_guard lock(mutex);
  auto cache = shared.lock();
  if (!cache) shared = cache = std::make_shared<SplineCache>(BSplineTranslationParams{}.cached_splines);
  return cache;
}

// `name` is one of translation_names() (the parameter's one_of has checked it).
inline std::unique_ptr<GraspTranslator> make_translator(const std::string& name) {
  if (name == "homography") return std::make_unique<HomographyTranslator>();
  if (name == "bspline") return std::make_unique<BSplineTranslator>(BSplineTranslationParams{}, shared_spline_cache());
  return std::make_unique<MomentsTranslator>();
}

}  // namespace agarre::tracking
