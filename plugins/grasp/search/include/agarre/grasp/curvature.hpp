// Discrete curvature and normals of a closed contour (thesis §5.2.7 step 1, eq. 5.2): the
// angular k-torsion [152, 153], and the k-cosine [163] as an alternative.
#pragma once

#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

#include "agarre/vision/contour.hpp"

namespace agarre::grasp {

enum class CurvatureMeasure {
  // Angle at p_i between p_a and p_b, the averages of the k points before and after (eq. 5.2).
  k_torsion,
  // Angle at p_i between p_{i-k} and p_{i+k} (the arc-cosine of the k-cosine).
  k_cosine,
};

// Convention used everywhere in this library: the curvature of a point is that ANGLE, in
// degrees, in [0, 180]. 180 is a straight contour, small values a sharp corner; "curvature
// below the threshold alpha" (§5.2.6) therefore means angle >= alpha.
struct PointGeometry {
  double angle_deg = 0.0;
  // Unit normal pointing INTO the object (into the material), from the tangent p_b - p_a and the
  // clockwise convention: on the right of the way along an external contour, on the left
  // along a hole. The force a finger applies at the point is along it, in squeezing and in
  // expansion grasps alike.
  cv::Point2d inward_normal;
  // False when the neighbourhood is degenerate (coincident averages, zero tangent): angle 0
  // and zero normal, so the point never counts as flat.
  bool valid = false;
};

// Wrap-around neighbourhoods. Preconditions: k >= 1, 0 <= index < contour.point_count(),
// contour.point_count() >= min_points_for_k(k).
PointGeometry point_geometry(const vision::Contour& contour, int index, int k, CurvatureMeasure measure);

// Every point of the contour; `out` is resized (its buffer reused). Leaves `out` empty when
// the contour is too short for k.
void contour_geometry(const vision::Contour& contour, int k, CurvatureMeasure measure,
                      std::vector<PointGeometry>& out);

// A neighbourhood of k points on each side needs 2k + 1 distinct points.
inline int min_points_for_k(int k) { return 2 * k + 1; }

}  // namespace agarre::grasp
