// A rigid transform ^{c'}T_c between two frames (thesis eq. 4.1) and the roll-pitch-yaw
// convention of eq. 4.2: R = Rz(alpha) Ry(beta) Rx(gamma).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace agarre::vision {

// Roll-pitch-yaw angles of eq. 4.2: first gamma about X, then beta about Y, last alpha about
// Z, all about the fixed axes of the source frame. R = Rz(alpha) Ry(beta) Rx(gamma).
struct RpyAngles {
  double alpha_rad = 0.0;  // α, about Z (applied last)
  double beta_rad = 0.0;   // β, about Y
  double gamma_rad = 0.0;  // γ, about X (applied first)
};

// Elementary rotations (right-handed, positive angle turns Y towards Z, Z towards X, X towards Y).
Eigen::Matrix3d rotation_x(double angle_rad);
Eigen::Matrix3d rotation_y(double angle_rad);
Eigen::Matrix3d rotation_z(double angle_rad);
// R_RPY(alpha, beta, gamma) = Rz(alpha) Ry(beta) Rx(gamma)  (eq. 4.2)
Eigen::Matrix3d rotation_rpy(const RpyAngles& angles);
// Inverse of rotation_rpy for a rotation matrix, with beta in [-pi/2, pi/2] and alpha, gamma in
// (-pi, pi]. At beta = ±pi/2 (gimbal lock) only alpha ∓ gamma is defined: gamma is set to 0.
RpyAngles rpy_from_rotation(const Eigen::Matrix3d& rotation);

// ^{to}T_{from}: maps the coordinates of a point in frame `from` to frame `to`,
//   P_to = R P_from + t.
// Written as its rotation and translation; matrix() gives the 4x4 homogeneous form of eq. 4.1.
class RigidTransform {
 public:
  RigidTransform();  // identity
  RigidTransform(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation_m);

  // From the six-parameter manifold {t_x, t_y, t_z, alpha, beta, gamma} of §4.1.1.
  static RigidTransform from_rpy(const Eigen::Vector3d& translation_m, const RpyAngles& angles);
  static RigidTransform translation(const Eigen::Vector3d& translation_m);
  // From a 4x4 homogeneous matrix; nullopt (and `why` filled) unless its top-left 3x3 block is a
  // rotation (orthonormal, determinant +1, to `tolerance`) and its last row is (0 0 0 1).
  static std::optional<RigidTransform> from_matrix(const Eigen::Matrix4d& m, std::string* why = nullptr,
                                                   double tolerance = 1e-6);

  const Eigen::Matrix3d& rotation() const { return rotation_; }
  const Eigen::Vector3d& translation_m() const { return translation_m_; }
  RpyAngles rpy() const { return rpy_from_rotation(rotation_); }
  Eigen::Matrix4d matrix() const;

  // ^{a}T_{c} = ^{a}T_{b} * ^{b}T_{c}
  RigidTransform operator*(const RigidTransform& rhs) const;
  // ^{from}T_{to} for this ^{to}T_{from}
  RigidTransform inverse() const;
  // P_to for P_from
  Eigen::Vector3d apply(const Eigen::Vector3d& point_m) const;
  Eigen::Vector3d operator*(const Eigen::Vector3d& point_m) const { return apply(point_m); }

  // Angle of the rotation part (0 for a pure translation), in [0, pi].
  double rotation_angle_rad() const;
  bool is_approx(const RigidTransform& other, double tolerance = 1e-12) const;

 private:
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d translation_m_;
};

}  // namespace agarre::vision
