// The finger pads against the object (issue 24; a departure from the thesis, docs/grasp-search.md
// "Finger pads"). The thesis's grasp is two contour points; a real finger is a pad of some width
// that comes down beside the object at the pre-grasp opening and closes along the grasp line. On
// an outline with limbs (legs, tentacles, a jagged rim) it can land on, or close against, another
// part of the object than its contact. A pad is clear when the rectangle it sweeps (its width
// across the grasp line, from the contact out to the pre-grasp opening plus its thickness along
// it) holds no pixel of the silhouette but those at its contact.
#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "agarre/grasp/gripper.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::grasp {

// Object pixels this far beyond a contact, along the grasp line, are still the contact: the
// contour's pixel steps and a flat region's slight bends (alpha >= 160 deg) are not a limb.
inline constexpr double kPadContactDepth_px = 3.0;

// The silhouette once per search: its contour points bucketed in a grid, and rasterised (external
// contour filled, holes cut out). A rectangle holds object pixels when a contour point lies in it,
// or else when it lies wholly inside the silhouette, which one pixel of it tells: a pad costs the
// contour points near it, not every pair of contour points nor every pixel it covers.
class PadChecker {
 public:
  void set_object(const vision::ObjectDescription& object);
  // True when the pad of the finger at `contact`, closing towards `other`, sweeps no object pixel
  // beyond kPadContactDepth_px of the contact (gripper.pad_width_px across the line, from the
  // contact out to gripper.pad_reach_px).
  bool pad_clear(cv::Point2d contact, cv::Point2d other, const GripperModel& gripper) const;
  bool pads_clear(cv::Point2d p1, cv::Point2d p2, const GripperModel& gripper) const {
    return pad_clear(p1, p2, gripper) && pad_clear(p2, p1, gripper);
  }
  // Whether the silhouette covers the image pixel nearest to p.
  bool covers(cv::Point2d p) const;

 private:
  cv::Mat1b mask_;     // the silhouette over its bounding box
  cv::Point origin_;   // the image pixel of mask_(0, 0)
  std::vector<cv::Point2d> points_;  // every contour's, ordered by grid cell
  std::vector<int> cell_start_;      // points_[cell_start_[c], cell_start_[c + 1]) lie in cell c
  int cells_x_ = 0, cells_y_ = 0;
};

}  // namespace agarre::grasp
