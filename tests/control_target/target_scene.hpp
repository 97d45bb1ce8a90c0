// The hand-computed scene of the target-generator tests, in the left camera frame of the
// simulated head (fx = fy = 666.67 px, principal point (319.5, 239.5), baseline 6 cm):
//  - the landmark segment from (0.01, 0.06, 0.2) to (0.05, 0.06, 0.2) m, 4 cm long, fingers at
//    the bottom border, so V_ln = (1, 0, 0) and V_lnn = (0, -1, 0);
//  - a rectangular object 30 cm away, turned by 30° in its plane: in its own frame it spans
//    x in [-0.02, 0.03], y in [-0.01, 0.04] m and the grasp points are (-0.015, 0) and (0.015, 0),
//    so d_g = 0.03, the base is the side y = -0.01 (d_bl,g = 0.01), h_bb = 0.05, w_bb1 = 0.02 (the
//    end on grasp point 1's side, x = -0.02) and w_bb2 = 0.03.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "agarre/control/grasp_aligned_box.hpp"
#include "agarre/control/landmark_segment.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::control::testing {

const vision::StereoHead& sim_head();

// The landmark template of algorithm 6.1: a 4 cm x 3 cm rectangle 20 cm away, its bottom side
// from (0.01, 0.06) turned by `angle_deg` (left camera frame).
std::vector<Eigen::Vector3d> template_corners(double angle_deg);
// A 3D polygon (left camera frame) filled dark (40) on a light (210) 640x480 image of one camera:
// a pixel is the polygon's when its centre is inside the projection (pixel.hpp's convention;
// cv::fillPoly also fills the pixels an edge only touches, which would bias by half a pixel).
cv::Mat render_template(const std::vector<Eigen::Vector3d>& polygon_left_m, vision::CameraSide side);

// The landmark of the scene (or another segment) in both images.
LandmarkImage landmark_image(const Eigen::Vector3d& p1_left_m, const Eigen::Vector3d& p2_left_m,
                             ImageBorder border = ImageBorder::bottom);
LandmarkImage scene_landmark();

// A planar object parallel to the image planes: its outline and grasp points in its own frame
// (x, y in metres), placed at `origin_left_m` and turned by `angle_deg` about the camera's Z.
struct PlanarObject {
  std::vector<Eigen::Vector2d> outline;
  Eigen::Vector2d g1{-0.015, 0.0};
  Eigen::Vector2d g2{0.015, 0.0};
  Eigen::Vector3d origin_left_m{0.02, 0.0, 0.3};
  double angle_deg = 30.0;

  Eigen::Vector3d in_left(const Eigen::Vector2d& p) const;
};
PlanarObject scene_object();  // the rectangle above
PlanarObject rectangle(double x_min, double x_max, double y_min, double y_max);

// The object seen by both cameras: the grasp points and the outline densified to ~1 px steps.
struct ObjectViews {
  std::vector<cv::Point2d> left_contour;
  std::vector<cv::Point2d> right_contour;
  GraspView view;  // spans into the contours above: keep the ObjectViews alive
};
// Returned by pointer so that the view's spans stay valid.
std::unique_ptr<ObjectViews> observe(const PlanarObject& object);

}  // namespace agarre::control::testing
