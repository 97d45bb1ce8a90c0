#include "agarre/tracking/moments_translator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "agarre/tracking/translation_steps.hpp"

namespace agarre::tracking {

std::string_view to_string(TranslationStatus status) {
  switch (status) {
    case TranslationStatus::ok: return "ok";
    case TranslationStatus::empty_object: return "empty_object";
    case TranslationStatus::axes_undefined: return "axes_undefined";
    case TranslationStatus::too_few_corners: return "too_few_corners";
    case TranslationStatus::homography_failed: return "homography_failed";
    case TranslationStatus::off_contour: return "off_contour";
    case TranslationStatus::spline_failed: return "spline_failed";
  }
  return "unknown";
}

void validate(const MomentsTranslationParams& params) {
  if (!(params.min_anisotropy >= 0.0 && params.min_anisotropy < 1.0))
    throw std::invalid_argument("min_anisotropy must be in [0, 1), got " + std::to_string(params.min_anisotropy));
  if (!(params.min_skewness >= 0.0 && std::isfinite(params.min_skewness)))
    throw std::invalid_argument("min_skewness must be >= 0, got " + std::to_string(params.min_skewness));
}

double anisotropy(const vision::ObjectDescription& object) {
  const auto& m = object.moments;
  const double sum = m.inertia_max + m.inertia_min;
  return sum > 0.0 ? (m.inertia_max - m.inertia_min) / sum : 0.0;
}

MomentsTranslator::MomentsTranslator(MomentsTranslationParams params) : params_(params) { validate(params_); }

TranslationResult MomentsTranslator::translate(const grasp::GraspDescription& grasp,
                                               const vision::ObjectDescription& object) {
  TranslationResult result;
  if (!usable_object(object, result)) return result;
  for (const auto* which : {&grasp.object(), &object}) {
    const double a = anisotropy(*which);
    if (a < params_.min_anisotropy) {
      std::ostringstream why;
      why << "the " << (which == &object ? "new" : "old") << " object is nearly isotropic (anisotropy " << a
          << " < min_anisotropy " << params_.min_anisotropy
          << "): its inertia axes are undefined, so no grasp can be placed relative to them; use the homography";
      result.status = TranslationStatus::axes_undefined;
      result.reason = why.str();
      return result;
    }
  }
  const grasp::ObjectFrame from = grasp::object_frame(grasp.object(), params_.min_skewness);
  grasp::ObjectFrame to = grasp::object_frame(object, params_.min_skewness);
  if (!(from.oriented_by_skewness && to.oriented_by_skewness)) {
    if (from.min_axis.dot(to.min_axis) < 0.0) {
      to.min_axis = -to.min_axis;
      to.max_axis = -to.max_axis;
    }
    result.note = "the axis sign was taken from the previous object (continuity): the silhouette is too symmetric "
                  "for its skewness to orient it";
  }
  const auto relative = grasp::relative_location(from, grasp.point1(), grasp.point2());
  if (!relative) {
    result.status = TranslationStatus::off_contour;
    result.reason = "the grasp's two points coincide";
    return result;
  }
  std::tie(result.mapped1, result.mapped2) = grasp::points_of(to, *relative);
  finish_translation(grasp, object, result);
  return result;
}

}  // namespace agarre::tracking
