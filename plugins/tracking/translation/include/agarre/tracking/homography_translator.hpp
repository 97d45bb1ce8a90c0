// Translation through the homography between two contours (thesis §5.3.3): corners as the
// highest curvature peaks of the old external contour, matched on the new one by comparing
// neighbourhoods of the curvature functions, the homography from the matches, the grasp points
// mapped and put back on the new contour. Invariant to the 6 d.o.f. of a plane seen from a
// moving camera.
#pragma once

#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/tracking/grasp_translator.hpp"
#include "agarre/vision/contour.hpp"

namespace agarre::tracking {

struct HomographyTranslationParams {
  int corner_count = 4;  // curvature peaks used as matches (4 in the thesis; more: RANSAC)
  // Both external contours are resampled to this many points evenly spaced along their length,
  // so that the curvature functions of differently scaled views can be compared sample by sample.
  int samples = 256;
  // k of the k-torsion on the resampled contour, as a fraction of the samples (0.02: k = 5).
  double curvature_k_fraction = 0.02;
  // Non-maximum suppression: no two corners closer than this fraction of the contour.
  double suppression_fraction = 0.08;
  // A corner's curvature neighbourhood compared on the other contour: half-width, as a
  // fraction of the contour.
  double neighbourhood_fraction = 0.06;
  // How far from where the global alignment puts it a corner's match is searched, fraction of
  // the contour: perspective stretches some arcs more than others.
  double search_fraction = 0.08;
  // A corner must turn the contour by at least this (180 minus the k-torsion angle), deg.
  double min_corner_turn_deg = 25.0;
  double ransac_threshold_px = 3.0;  // with more than four matches
  // Alignments of the curvature functions whose cost is within this ratio of the best are
  // symmetric alternatives (a rectangle has four); the one that moves the corners least wins.
  double alignment_tie_ratio = 1.3;
};

// Throws std::invalid_argument naming the parameter when a value is out of range.
void validate(const HomographyTranslationParams& params);

class HomographyTranslator final : public GraspTranslator {
 public:
  explicit HomographyTranslator(HomographyTranslationParams params = {});
  std::string_view name() const override { return "homography"; }
  TranslationResult translate(const grasp::GraspDescription& grasp, const vision::ObjectDescription& object) override;
  // The homography of the last successful translation (old image -> new image).
  const cv::Matx33d& homography() const { return homography_; }
  const HomographyTranslationParams& params() const { return params_; }

 private:
  HomographyTranslationParams params_;
  cv::Matx33d homography_ = cv::Matx33d::eye();
  std::vector<cv::Point2d> from_samples_, to_samples_;
  std::vector<double> from_turn_, to_turn_;
  vision::Contour scratch_;
  std::vector<cv::Point2f> from_points_, to_points_;
};

}  // namespace agarre::tracking
