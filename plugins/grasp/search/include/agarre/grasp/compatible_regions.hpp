// Pairs of compatible grasp regions (thesis §5.2.7 step 2, figure 5.5): opposed normals and
// confronted regions, within a contour and across contours, classified as squeezing or expansion.
#pragma once

#include <span>
#include <vector>

#include "agarre/grasp/grasp_regions.hpp"
#include "agarre/grasp/grasp_type.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp {

struct RegionPair {
  int first = 0;   // indices into the region list
  int second = 0;
  GraspType type = GraspType::squeezing;
};

// Regions a and b are compatible when
//  1. the angle between their normals is pi +/- 2 beta, and
//  2. each region swept along its normal meets the other (their extents across the normal
//     overlap, in both regions' frames; the sweep widens with the friction cone, half-angle
//     beta, see docs/grasp-search.md);
// squeezing when both inward normals point towards the other region, expansion when both point
// away from it; pairs with one normal each way are not compatible. Appends to `out`.
void compatible_pairs(const vision::ObjectDescription& object, std::span<const GraspRegion> regions,
                      double beta_deg, std::vector<RegionPair>& out);

}  // namespace agarre::grasp
