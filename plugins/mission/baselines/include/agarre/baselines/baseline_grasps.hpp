// Two baseline grasps for the grasp campaign (issue 8), computed on the same object descriptions
// the thesis's grasp search sees (thesis §4.2.4: contours with holes and the silhouette's moments),
// to compare its grasp (§5.2.7) against in the same run:
//   naive      the line through the centroid perpendicular to the minimum-inertia axis (the
//              "across the object at its middle" grasp), the contacts where it leaves the
//              silhouette: the outermost crossings of the external contour;
//   antipodal  pairs of contour points sampled evenly along the external contour (corners left
//              out: a fingertip needs a locally flat contact), kept when the
//              line joining them lies inside both friction cones (force closure for two point or
//              soft-finger contacts with friction mu in the plane, Nguyen 1988) and the fingers
//              fit, scored by the angle margin left in the cones and the line's distance to the
//              centroid, with a small preference for the narrower way; the best pair.
// Plain values on pixels; no framework. A result names its contacts by location coordinates on
// the external contour (contour 0), so GraspDescription::from_location builds the grasp.grasp
// description from it (baseline_selection.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/grasp/gripper.hpp"
#include "agarre/vision/object_description.hpp"

namespace agarre::baselines {

struct ContactPair {
  vision::LocationCoord first, second;  // on the external contour (contour 0)
  cv::Point2d point1, point2;           // the contour points, full-image px
  double score = 0.0;                   // the method's score (naive: 0)
};

struct BaselineResult {
  std::optional<ContactPair> pair;
  std::string reason;   // why there is none, or a sentence about the pair found
  int candidates = 0;   // antipodal: pairs that became the best so far and passed every test
};

// The naive grasp. Without defined inertia axes (a disk, a square) the minimum axis is +u by the
// moments' convention, so the grasp line is vertical in the image.
BaselineResult naive_grasp(const vision::ObjectDescription& object, const grasp::GripperModel& gripper);

struct AntipodalParams {
  grasp::GripperModel gripper;
  double friction = 0.4;         // mu: the friction cones' half-angle is atan(mu)
  int samples = 120;             // contour points sampled (every pair of them is tried)
  int normal_k = 0;              // the normal at a point from the points k before and after; 0: half the finger width
  double max_turn_deg = 20.0;    // a contact's contour must turn by at most this over the k points either side (no corners)
  double centroid_weight = 1.0;  // score = margin - centroid_weight * distance / sqrt(area) - stickiness * move / sqrt(area)
  double opening_weight = 0.2;   // - opening_weight * opening / sqrt(area): the narrower way wins a tie
  double stickiness = 3.0;       // how much a pair far from the previous one costs (keeps the choice steady)
};

// `previous`: the contacts chosen on the previous image (either order), or nullptr.
BaselineResult antipodal_grasp(const vision::ObjectDescription& object, const AntipodalParams& params,
                               const std::pair<cv::Point2d, cv::Point2d>* previous = nullptr);

// Geometry shared by both (contour_normals.cpp).
// Unit inward normal of a closed ring at point i, from the chord between the points k before
// and after it; (0, 0) when that chord is degenerate.
cv::Point2d inward_normal(const std::vector<cv::Point2d>& ring, int i, int k);
// Twice the signed area (shoelace): positive for a ring counter-clockwise in (u, v) axes.
double signed_area2(const std::vector<cv::Point2d>& ring);
// Even-odd point-in-polygon test.
bool inside(const std::vector<cv::Point2d>& ring, cv::Point2d p);
// Index of the ring point nearest to p (-1 for an empty ring).
int nearest_index(const std::vector<cv::Point2d>& ring, cv::Point2d p);

}  // namespace agarre::baselines
