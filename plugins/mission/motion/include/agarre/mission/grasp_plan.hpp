// The end of the approach (issue 8 "final close"; thesis §6.3.2: the visual approach stops short
// of the grasp, and §7.3: contact sensing to finish it): from the last visual estimate of the two
// grasp points (3D, reconstructed from both images), the tool poses above the grasp and at it, and
// the opening. The fingers close along X_e, so X_e goes along the grasp line; the fingertips end
// a few millimetres above the table (the robot's workspace model), or at mid-thickness for an
// object thinner than twice that. The opening leaves, beyond each grasp point, the margin plus
// how far the fingers may be off across the grasp line (issue 24: the arm's fingers, opened to
// the width plus 4 mm each side, landed on the object).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace agarre::mission {

struct GraspPlanParams {
  double table_z_m = 0.0;             // the table top in the world frame
  double fingertip_height_m = 0.0025;  // tcp (the fingertips) above the table when closing
  double clearance_m = 0.03;          // tcp above the object's top before the descent
  double opening_margin_m = 0.004;    // each side, beyond the grasp points
  // Each side too: how far the fingers may be off the plan across the grasp line when they come
  // down (the grasp points' stereo estimate with a rough calibration, measured 2-2.5 mm, and the
  // arm's tracking, under 0.3 mm in the descent). Given up, down to zero, where the gripper's
  // largest opening would be exceeded: only the margins are required.
  double lateral_error_m = 0.003;
  double max_opening_m = 0.10;        // the gripper's largest opening
};

struct GraspPlan {
  Eigen::Isometry3d above = Eigen::Isometry3d::Identity();     // world_T_e before the descent
  Eigen::Isometry3d at_grasp = Eigen::Isometry3d::Identity();  // world_T_e when closing
  double grasp_width_m = 0.0;  // between the grasp points
  double opening_m = 0.0;      // the width to open the fingers to (at most the gripper's largest)
  double top_z_m = 0.0;        // the object's top, where the grasp points lie
  std::string error;           // why there is no plan; empty when there is one
  bool ok() const { return error.empty(); }
};

// p1, p2: the grasp points in the world frame. The tool's yaw is the grasp line's, of the two
// opposite ones the nearer to `current_yaw_rad` (less turning).
GraspPlan plan_grasp(const Eigen::Vector3d& p1_world, const Eigen::Vector3d& p2_world, double current_yaw_rad,
                     const GraspPlanParams& params);

}  // namespace agarre::mission
