#include "agarre/mission/tcp_motion.hpp"

#include <cmath>

namespace agarre::mission {

std::optional<Eigen::Isometry3d> pose_from_vector(const std::vector<double>& v) {
  if (v.size() != 7) return std::nullopt;
  for (double x : v)
    if (!std::isfinite(x)) return std::nullopt;
  Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
  if (q.norm() < 1e-9) return std::nullopt;
  q.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return pose;
}

std::vector<double> to_vector(const Screw& screw) { return {screw.data(), screw.data() + 6}; }

Eigen::Isometry3d tool_down(const Eigen::Vector3d& position, double yaw_rad) {
  const Eigen::Vector3d x(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = position;
  return pose;
}

double tool_yaw(const Eigen::Isometry3d& pose) { return std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)); }

Screw screw_towards(const Eigen::Isometry3d& current, const Eigen::Isometry3d& goal, const MotionGains& gains) {
  // The remaining motion, expressed in e: the screw is in e, and e turns as it moves.
  const Eigen::Matrix3d r_t = current.linear().transpose();
  Eigen::Vector3d v = gains.linear_gain * (r_t * (goal.translation() - current.translation()));
  const Eigen::AngleAxisd turn(r_t * goal.linear());
  Eigen::Vector3d w = gains.angular_gain * turn.angle() * turn.axis();
  if (const double n = v.norm(); n > gains.max_linear_m_s) v *= gains.max_linear_m_s / n;
  if (const double n = w.norm(); n > gains.max_angular_rad_s) w *= gains.max_angular_rad_s / n;
  Screw s;
  s << v, w;
  return s;
}

bool reached(const Eigen::Isometry3d& current, const Eigen::Isometry3d& goal, double position_m, double angle_rad) {
  const Eigen::AngleAxisd turn(current.linear().transpose() * goal.linear());
  return (goal.translation() - current.translation()).norm() <= position_m && std::abs(turn.angle()) <= angle_rad;
}

}  // namespace agarre::mission
