// Grasp translation through a B-spline (thesis §4.4, §5.3.1): a spline is set up on the old
// object's external contour, the grasp points get RRP coordinates on its samples, the spline is
// carried rigidly onto the new contour (similarity, 4 d.o.f.), and the same RRP coordinates name
// the grasp points on the moved samples. The third GraspTranslator, beside moments and homography.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "agarre/tracking/bspline_rrp.hpp"
#include "agarre/tracking/bspline_setup.hpp"
#include "agarre/tracking/contour_index_cache.hpp"
#include "agarre/tracking/contour_registration.hpp"
#include "agarre/tracking/grasp_translator.hpp"
#include "agarre/tracking/spline_cache.hpp"

namespace agarre::tracking {

inline SetupParams fine_setup() {
  SetupParams params;
  params.accuracy_px = 1.0;
  return params;
}

struct BSplineTranslationParams {
  // The spline on the old contour. The grasp points are carried on it, so its accuracy E bounds
  // the translation's: 1 px (the set-up's default of 3 px costs about 2 px of translation error).
  SetupParams setup = fine_setup();
  // The samples that carry the RRP coordinates. 16 contour points between samples: the points
  // are found on the spline to about 0.1 px (4, the tracker's, quantises them to about 1 px).
  SplineSampling sampling{100, 16};
  // The translation is refused when the set-up leaves a contour point farther than this from
  // the spline (px): it did not reach its accuracy, and the grasp points would be as far off.
  double max_setup_error_px = 3.0;
  ContourRegistrationParams registration;  // the spline carried onto the new contour
  // The registration is refused above this RMS residual (px): the new contour is not a
  // similar view of the old one (a perspective change, another object).
  double max_rms_residual_px = 4.0;
  // The initial rotations are tried smallest first; the first registration with an RMS
  // residual at most accept_rms_residual_px (px) pairing at least accept_inlier_fraction of the
  // samples ends the search (between frames of a sequence: the first, "no rotation", mostly).
  double accept_rms_residual_px = 1.0;
  double accept_inlier_fraction = 0.9;
  // The inertia axes propose rotations for the initial pose only when both silhouettes are at
  // least this anisotropic ((Imax - Imin) / (Imax + Imin)); else only "no rotation" is tried.
  double min_anisotropy = 0.02;
  // Splines kept for the objects seen last (algorithm 5.2 translates every grasp of the
  // tracking window from its own object: one set-up per object, not per translation).
  int cached_splines = 24;  // left and right objects, when shared by the tracker and the stereo translation
  // The spline of an object is also the one registered on it (by a translation, or carried over
  // from the object cached last) when no contour point is farther than this from it (px): the
  // spline is then tracked from frame to frame, as in §5.3.1, instead of set up again on each
  // new contour (a set-up costs a few milliseconds on a complex outline, a registration a
  // tenth of that). 0: a set-up for every new object.
  double reuse_max_error_px = 1.5;
};

// Throws std::invalid_argument naming the parameter when a value is out of range.
void validate(const BSplineTranslationParams& params);

class BSplineTranslator final : public GraspTranslator {
 public:
  // `cache` may be shared with the other translators that see the same objects and use the
  // same parameters (the tracker and the stereo translation); null: a cache of its own.
  explicit BSplineTranslator(BSplineTranslationParams params = {}, std::shared_ptr<SplineCache> cache = nullptr);
  std::string_view name() const override { return "bspline"; }
  TranslationResult translate(const grasp::GraspDescription& grasp, const vision::ObjectDescription& object) override;
  const BSplineTranslationParams& params() const { return params_; }
  // The spline of the last successful translation, on the new object.
  const ClosedBSpline& last_spline() const { return last_spline_; }

 private:
  // The spline of `object`'s external contour (cached, carried or set up); null with `reason`
  // set.
  std::shared_ptr<const CachedSpline> spline_for(const vision::ObjectDescription& object, std::string& reason);
  struct Carried {
    ClosedBSpline spline;
    double set_up_density = 0.0;  // of the set-up it descends from (CachedSpline)
  };
  // The newest cached spline registered onto `object` (centroid onto centroid, no turn), when
  // the registration fits closely; else nullopt.
  std::optional<Carried> registered_newest(const vision::ObjectDescription& object) const;
  // `carried`, registered onto `object`, when it fits it as a set-up would, or once repaired
  // where it does not (repair_bspline, within max_setup_error_px); else nullopt.
  std::optional<Carried> fitted(const vision::ObjectDescription& object, Carried carried) const;
  // `set_up_density`: of the set-up it descends from; 0: it is one. `checked`: see CachedSpline.
  std::shared_ptr<const CachedSpline> remember(const vision::ObjectDescription& object, ClosedBSpline spline,
                                               double set_up_density = 0.0, bool checked = true);

  BSplineTranslationParams params_;
  std::shared_ptr<SplineCache> cache_;
  ContourIndexCache new_contours_;  // the grid of the contour translated onto last
  ClosedBSpline last_spline_;
};

}  // namespace agarre::tracking
