// The feasibility tests of the target grasp (thesis §6.4.4, figures 6.5 and 6.6): the grasp-size
// test and the observability test, each with a sentence when it fails.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "agarre/vision/projection.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::control {

struct Feasibility {
  bool grasp_size_ok = false;  // d_g1,2 <= d_ln1,2
  bool observable = false;     // the target bounding box inside both images
  std::vector<std::string> reasons;  // one sentence per failure
  bool feasible() const { return grasp_size_ok && observable; }
};

// Grasp-size test (figure 6.5).
bool grasp_size_test(double grasp_size_m, double landmark_length_m, std::vector<std::string>& reasons);
// Observability test (figure 6.6): every corner of the target box projects onto its image
// (in front of the camera, 0 <= u, v and within dim_u, dim_v), or within `margin_px` of it. A
// departure when margin_px > 0: the box is the object's grasp-aligned bounding box, whose
// corners lie beyond the silhouette unless the object fills them, so a corner a few pixels out
// does not mean the object leaves the image (0: the thesis's test).
bool observability_test(const std::array<vision::Projection, 4>& left_corners,
                        const std::array<vision::Projection, 4>& right_corners, const vision::StereoHead& head,
                        std::vector<std::string>& reasons, double margin_px = 0.0);

}  // namespace agarre::control
