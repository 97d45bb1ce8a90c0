// Damped least squares with variable damping and joint-limit clamping (thesis §6.6). A joint
// that would cross its stop is frozen and the rest re-solved without it, so the end effector
// keeps its direction with the remaining joints instead of being dragged off by a clamp.
#include "agarre/sim/resolved_rate.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace agarre::sim {
namespace {

// Largest velocity allowed towards the upper (sign +1) or lower (-1) limit.
double allowed_speed(double q, double limit, double sign, double vmax, const ResolvedRateParams& p) {
  const double distance = sign > 0 ? limit - q : q - limit;
  const double ramp = (distance - p.limit_stop_rad) / p.limit_buffer_rad;
  return vmax * std::clamp(ramp, 0.0, 1.0);
}

}  // namespace

Eigen::Matrix<double, 6, 1> ResolvedRate::to_world(const EndEffectorScrew& command, const Eigen::Matrix3d& world_R_e,
                                                   const Eigen::Vector3d& held_axis_world) const {
  Eigen::Matrix<double, 6, 1> screw;
  screw.head<3>() = world_R_e * command.linear_m_s;
  if (!command.four_dof) {
    screw.tail<3>() = world_R_e * command.angular_rad_s;
    return screw;
  }
  // wz about Z_e, plus a correction that turns Z_e back onto the held axis (no wx, wy drift).
  const Eigen::Vector3d z = world_R_e.col(2);
  screw.tail<3>() = command.angular_rad_s.z() * z + params_.axis_hold_gain * z.cross(held_axis_world);
  return screw;
}

ResolvedRateResult ResolvedRate::compute(const Jacobian& jacobian_world, const Eigen::Matrix<double, 6, 1>& screw_world,
                                         const Eigen::VectorXd& q, const Eigen::VectorXd& lower,
                                         const Eigen::VectorXd& upper, const Eigen::VectorXd& velocity_limits) const {
  const Eigen::Index n = jacobian_world.cols();
  ResolvedRateResult r;
  r.joint_velocities = Eigen::VectorXd::Zero(n);
  if (!screw_world.allFinite() || !q.allFinite()) return r;

  Eigen::Array<bool, Eigen::Dynamic, 1> frozen = Eigen::Array<bool, Eigen::Dynamic, 1>::Constant(n, false);
  Eigen::VectorXd qdot = Eigen::VectorXd::Zero(n);
  for (Eigen::Index pass = 0; pass <= n; ++pass) {
    Jacobian j = jacobian_world;
    for (Eigen::Index i = 0; i < n; ++i)
      if (frozen(i)) j.col(i).setZero();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd.singularValues();
    const double s_min = s.size() < 6 ? 0.0 : s(s.size() - 1);
    double lambda2 = 0.0;
    if (s_min < params_.singular_region) {
      const double ratio = s_min / params_.singular_region;
      lambda2 = (1.0 - ratio * ratio) * params_.max_damping * params_.max_damping;
    }
    // J^T (J J^T + λ² I)^-1 = V diag(σ / (σ² + λ²)) U^T
    Eigen::VectorXd gains(s.size());
    for (Eigen::Index k = 0; k < s.size(); ++k) {
      const double d = s(k) * s(k) + lambda2;
      gains(k) = d > 1e-300 ? s(k) / d : 0.0;
    }
    qdot = svd.matrixV() * gains.asDiagonal() * (svd.matrixU().transpose() * screw_world);
    r.smallest_singular_value = s_min;
    r.damping = std::sqrt(lambda2);

    bool newly_frozen = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (frozen(i)) continue;
      const double sign = qdot(i) > 0.0 ? 1.0 : -1.0;
      const double allowed = allowed_speed(q(i), sign > 0 ? upper(i) : lower(i), sign, velocity_limits(i), params_);
      if (allowed <= 0.0 && qdot(i) != 0.0) {
        frozen(i) = true;
        newly_frozen = true;
      }
    }
    if (!newly_frozen) break;
  }
  for (Eigen::Index i = 0; i < n; ++i)
    if (frozen(i)) qdot(i) = 0.0;

  // One scale for the whole vector: the slow-down near the limits and the velocity limits.
  double scale = 1.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (qdot(i) == 0.0) continue;
    const double sign = qdot(i) > 0.0 ? 1.0 : -1.0;
    const double allowed = allowed_speed(q(i), sign > 0 ? upper(i) : lower(i), sign, velocity_limits(i), params_);
    scale = std::min(scale, allowed / std::abs(qdot(i)));
  }
  r.velocity_scale = scale;
  r.limited_joints = static_cast<int>(frozen.count());
  r.joint_velocities = scale * qdot;
  r.achieved_screw_world = jacobian_world * r.joint_velocities;
  return r;
}

}  // namespace agarre::sim
