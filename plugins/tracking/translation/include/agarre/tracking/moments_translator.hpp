// Translation through the grasp's location relative to the second-order moments (thesis §5.3.2):
// centroid and oriented minimum-inertia axis, invariant to translation, rotation and scale in
// the image plane (4 d.o.f.).
#pragma once

#include "agarre/tracking/grasp_translator.hpp"

namespace agarre::tracking {

struct MomentsTranslationParams {
  // Below this anisotropy (Imax - Imin) / (Imax + Imin) of either silhouette its inertia axes are
  // taken as undefined: for a square or a disk with contour noise the axis turns at random.
  double min_anisotropy = 0.02;
  // The axis's sign comes from the skewness along it (object_frame()) only when |skewness| is at
  // least this on BOTH objects; otherwise the new axis is turned to point the same way as the
  // old one (continuity), which holds while the object turns less than 90 deg between them.
  double min_skewness = 0.05;
};

// Throws std::invalid_argument naming the parameter when a value is out of range.
void validate(const MomentsTranslationParams& params);

class MomentsTranslator final : public GraspTranslator {
 public:
  explicit MomentsTranslator(MomentsTranslationParams params = {});
  std::string_view name() const override { return "moments"; }
  // The relative location (distC, angleWImin, distGP1, distGP2) in the old object's frame names
  // two points in the new object's frame; the line through them is put on the new contour
  // (snap_grasp_line()).
  TranslationResult translate(const grasp::GraspDescription& grasp, const vision::ObjectDescription& object) override;
  const MomentsTranslationParams& params() const { return params_; }

 private:
  MomentsTranslationParams params_;
};

// (Imax - Imin) / (Imax + Imin) of a silhouette, in [0, 1]; 0 when it has no area.
double anisotropy(const vision::ObjectDescription& object);

}  // namespace agarre::tracking
