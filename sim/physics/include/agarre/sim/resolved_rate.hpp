// Resolved-rate control of the arm (thesis §6.6, dynamic look-and-move): a velocity screw of the
// end effector, in its own frame e, becomes joint velocities by damped least squares, with
// joint-limit and joint-velocity handling. Called once per physics step by the arm.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "agarre/sim/arm_kinematics.hpp"

namespace agarre::sim {

// A velocity screw of the end effector expressed in e: linear velocity of the tcp (m/s) and
// angular velocity (rad/s). With `four_dof`, wx and wy are ignored and the approach axis Z_e is
// held at its direction when the 4-d.o.f. command began (thesis §6.3.3).
struct EndEffectorScrew {
  Eigen::Vector3d linear_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_rad_s = Eigen::Vector3d::Zero();
  bool four_dof = false;
};

struct ResolvedRateParams {
  // Damping λ² = (1 - (σ_min / singular_region)²) max_damping² when σ_min < singular_region
  // (Nakamura's variable damping), else 0: exact inverse away from singularities.
  double singular_region = 0.04;
  double max_damping = 0.04;
  // A joint moving towards a limit is slowed down linearly over the last `limit_buffer`
  // (rad or m) and stopped `limit_stop` before it.
  double limit_buffer_rad = 0.15;
  double limit_stop_rad = 0.01;
  // Gain (1/s) pulling Z_e back to its held direction in 4-d.o.f. mode.
  double axis_hold_gain = 2.0;
};

struct ResolvedRateResult {
  Eigen::VectorXd joint_velocities;  // rad/s (or m/s), what the joint motors are given
  Eigen::Matrix<double, 6, 1> achieved_screw_world = Eigen::Matrix<double, 6, 1>::Zero();  // J q̇
  double smallest_singular_value = 0.0;
  double damping = 0.0;        // λ used (0: undamped)
  double velocity_scale = 1.0;  // the factor applied to keep every joint within its limits
  int limited_joints = 0;       // joints frozen because they are at a limit
  bool damped() const { return damping > 0.0; }
  bool saturated() const { return velocity_scale < 1.0; }
  bool limited() const { return limited_joints > 0; }
};

// Stateless but for the work space; not thread-safe.
class ResolvedRate final {
 public:
  explicit ResolvedRate(ResolvedRateParams params = {}) : params_(params) {}
  const ResolvedRateParams& params() const { return params_; }

  // `jacobian_world` (6xN, reference point at the tcp), the tcp rotation `world_R_e`, the
  // commanded screw in e (already converted to world: `screw_world`), joint positions and
  // limits. The whole vector is scaled to respect the velocity limits, so the direction is kept.
  ResolvedRateResult compute(const Jacobian& jacobian_world, const Eigen::Matrix<double, 6, 1>& screw_world,
                             const Eigen::VectorXd& q, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                             const Eigen::VectorXd& velocity_limits) const;

  // The screw in the world for a command in e (with the 4-d.o.f. axis hold towards
  // `held_axis_world`, a unit vector, when `command.four_dof`).
  Eigen::Matrix<double, 6, 1> to_world(const EndEffectorScrew& command, const Eigen::Matrix3d& world_R_e,
                                       const Eigen::Vector3d& held_axis_world) const;

 private:
  ResolvedRateParams params_;
};

}  // namespace agarre::sim
