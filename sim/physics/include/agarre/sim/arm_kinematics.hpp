// Kinematics of the arm from its URDF with Orocos KDL (thesis §6.6): forward kinematics of the
// tool centre point and its 6xN Jacobian, and a numerical inverse for initial poses. The KDL
// chain is built here from the RobotDescription (Debian has no kdl_parser).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "agarre/sim/robot_description.hpp"

namespace agarre::sim {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;  // rows [vx vy vz wx wy wz]

// Not thread-safe (KDL's solvers keep work space); movable, not copyable.
class ArmKinematics final {
 public:
  // The chain of movable joints from `base_link` down to `tip_link`; nullopt with `error` set
  // when a link is missing or the tip is not below the base.
  static std::optional<ArmKinematics> create(const RobotDescription& robot, const std::string& base_link,
                                             const std::string& tip_link, std::string* error);
  ArmKinematics(ArmKinematics&&) noexcept;
  ArmKinematics& operator=(ArmKinematics&&) noexcept;
  ~ArmKinematics();

  int joint_count() const;
  const std::vector<std::string>& joint_names() const;  // root side first
  const Eigen::VectorXd& lower_limits() const;
  const Eigen::VectorXd& upper_limits() const;
  const Eigen::VectorXd& velocity_limits() const;
  const Eigen::VectorXd& effort_limits() const;

  // Tip pose in the base-link frame.
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;
  // Geometric Jacobian in the base-link frame, reference point at the tip: [v; ω] = J q̇.
  Jacobian jacobian(const Eigen::VectorXd& q) const;
  // Damped Newton iterations from `q` (the seed, overwritten), clamped to the limits; true when
  // the pose is reached to 1e-6 m and 1e-6 rad.
  bool inverse(const Eigen::Isometry3d& target_in_base, Eigen::VectorXd* q, int max_iterations = 500) const;

 private:
  struct Impl;
  explicit ArmKinematics(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The 6-vector [p_target - p; θ u] with θ u the rotation vector of R_target Rᵀ (base frame).
Eigen::Matrix<double, 6, 1> pose_error(const Eigen::Isometry3d& target, const Eigen::Isometry3d& pose);

}  // namespace agarre::sim
