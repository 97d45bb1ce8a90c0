// The scene the closed-loop tests servo on: the simulated stereo head, an object with two grasp
// points and four extra points on its plane, the goal pose of the end effector (the world
// frame), initial poses around it, and rough calibrations for the controller.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "agarre/control/control_law.hpp"
#include "agarre/control/servo_target.hpp"
#include "agarre/vision/rigid_transform.hpp"
#include "agarre/vision/stereo_calibration.hpp"

namespace agarre::control::testing {

// plugins/vision/camera/data/sim_stereo_head.xml (throws when it cannot be read).
vision::StereoCalibration sim_calibration();

// Grasp points 2.5 cm either side of a centre 25 cm in front of the left camera, the grasp line
// at 20° in the image, and four extra points on the object's plane; world = end effector at the
// goal, so the target is where the cameras see the points from the identity pose.
std::vector<Eigen::Vector3d> grasp_scene_points(const vision::StereoCalibration& truth);
inline constexpr int kSceneExtraPoints = 4;

// s* (the true projections at the goal) with depths reconstructed by `controller`'s head.
ServoTarget scene_target(const vision::StereoCalibration& truth, const vision::StereoCalibration& controller,
                         int point_count);

// ^wT_e for an offset from the goal: translation (m), then rotation by RPY angles (degrees).
vision::RigidTransform pose_offset(double dx_m, double dy_m, double dz_m, double rx_deg, double ry_deg, double rz_deg);

// A calibration as rough as the thesis claims the law tolerates (issue 6): focal lengths scaled,
// the baseline changed, the cameras' mounts turned and shifted.
struct CalibrationError {
  double focal_scale = 1.0;      // fx, fy of both cameras times this
  double baseline_delta_m = 0.0;
  double mount_angle_deg = 0.0;  // added to α, β and γ of the cameras' ^cT_e
  double mount_shift_m = 0.0;    // added to t_x, t_y, t_z
  // false: the same error for both cameras (the head mounted off as a whole, the cameras still
  // agree with each other); true: opposite errors (each camera off on its own).
  bool independent_mounts = false;
  std::string name() const;
};
vision::StereoCalibration with_error(const vision::StereoCalibration& truth, const CalibrationError& error);

struct ClosedLoopResult {
  ServoStatus status = ServoStatus::running;  // of the last step
  std::string reason;
  int iterations = 0;                // steps run (to convergence, or all of them)
  double initial_error_px = 0.0;
  double final_error_px = 0.0;       // max point-to-target distance after the last step's motion
  double max_rank_seen = 0.0;
  double translation_error_m = 0.0;  // of the final pose from the goal
  double rotation_error_deg = 0.0;
  double peak_linear_speed_m_s = 0.0;
};

// Runs the law on the plant from `initial` until it reports converged (or anything but
// running) or `max_iterations` steps have run. The plant uses `truth`, the law `controller`.
ClosedLoopResult run_closed_loop(const vision::StereoCalibration& truth, const vision::StereoCalibration& controller,
                                 const ControlLawParams& params, const vision::RigidTransform& initial,
                                 int point_count, int max_iterations);

}  // namespace agarre::control::testing
