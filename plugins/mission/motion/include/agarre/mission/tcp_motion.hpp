// Moving the tool centre point to a pose with a velocity screw (the mission's open-loop motions:
// pre-positioning height, the end of the approach, the lift, the back-offs; thesis §6.3.1, the
// control tasks before and after the visual approach). Plain C++ and Eigen, no framework.
//
// Poses are world_T_e (the end-effector frame e of docs/calibration.md: Z_e the approach axis,
// X_e the closing direction of the fingers). Screws are [vx vy vz wx wy wz] of e IN e, as
// sim.arm and control.visual_servo use them.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace agarre::mission {

using Screw = Eigen::Matrix<double, 6, 1>;

// A pose from [x y z qx qy qz qw] (m; ROS quaternion order, normalised here); nullopt when the
// vector has another size, a non-finite value or a zero quaternion.
std::optional<Eigen::Isometry3d> pose_from_vector(const std::vector<double>& v);
std::vector<double> to_vector(const Screw& screw);

// The tool pointing straight down (Z_e = -Z world) at `position`, X_e at `yaw_rad` about the
// world Z axis (Y_e = Z_e x X_e), as the simulator's start pose.
Eigen::Isometry3d tool_down(const Eigen::Vector3d& position, double yaw_rad);
// The yaw of X_e about world Z (for a tool pointing down).
double tool_yaw(const Eigen::Isometry3d& pose);

struct MotionGains {
  double linear_gain = 2.0;        // 1/s: speed per metre of remaining distance
  double angular_gain = 2.0;       // 1/s
  double max_linear_m_s = 0.05;    // the whole linear part is scaled down to this
  double max_angular_rad_s = 0.5;
};

// The screw in e that moves `current` towards `goal` (proportional, speed-capped, each part
// scaled as a whole so the path is straight).
Screw screw_towards(const Eigen::Isometry3d& current, const Eigen::Isometry3d& goal, const MotionGains& gains);

// Whether `current` is within `position_m` and `angle_rad` of `goal`.
bool reached(const Eigen::Isometry3d& current, const Eigen::Isometry3d& goal, double position_m, double angle_rad);

}  // namespace agarre::mission
