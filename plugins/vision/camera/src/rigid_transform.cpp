#include "agarre/vision/rigid_transform.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

namespace agarre::vision {

Eigen::Matrix3d rotation_x(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Eigen::Matrix3d r;
  r << 1, 0, 0,  //
      0, c, -s,  //
      0, s, c;
  return r;
}

Eigen::Matrix3d rotation_y(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Eigen::Matrix3d r;
  r << c, 0, s,  //
      0, 1, 0,   //
      -s, 0, c;
  return r;
}

Eigen::Matrix3d rotation_z(double angle_rad) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  Eigen::Matrix3d r;
  r << c, -s, 0,  //
      s, c, 0,    //
      0, 0, 1;
  return r;
}

Eigen::Matrix3d rotation_rpy(const RpyAngles& a) {
  return rotation_z(a.alpha_rad) * rotation_y(a.beta_rad) * rotation_x(a.gamma_rad);
}

// With R = Rz(a) Ry(b) Rx(g):
//   R(2,0) = -sin b,  R(2,1) = cos b sin g,  R(2,2) = cos b cos g,
//   R(0,0) = cos a cos b,  R(1,0) = sin a cos b.
// At cos b = 0 the first column vanishes except R(2,0); with g = 0, R(0,1) = -sin a and
// R(1,1) = cos a for both b = +pi/2 and b = -pi/2.
RpyAngles rpy_from_rotation(const Eigen::Matrix3d& r) {
  RpyAngles a;
  const double cos_beta = std::hypot(r(0, 0), r(1, 0));
  a.beta_rad = std::atan2(-r(2, 0), cos_beta);
  if (cos_beta > 1e-12) {
    a.alpha_rad = std::atan2(r(1, 0), r(0, 0));
    a.gamma_rad = std::atan2(r(2, 1), r(2, 2));
  } else {
    a.alpha_rad = std::atan2(-r(0, 1), r(1, 1));
    a.gamma_rad = 0.0;
  }
  return a;
}

RigidTransform::RigidTransform() : rotation_(Eigen::Matrix3d::Identity()), translation_m_(Eigen::Vector3d::Zero()) {}

RigidTransform::RigidTransform(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation_m)
    : rotation_(rotation), translation_m_(translation_m) {}

RigidTransform RigidTransform::from_rpy(const Eigen::Vector3d& translation_m, const RpyAngles& angles) {
  return RigidTransform(rotation_rpy(angles), translation_m);
}

RigidTransform RigidTransform::translation(const Eigen::Vector3d& translation_m) {
  return RigidTransform(Eigen::Matrix3d::Identity(), translation_m);
}

std::optional<RigidTransform> RigidTransform::from_matrix(const Eigen::Matrix4d& m, std::string* why,
                                                          double tolerance) {
  auto refuse = [why](const std::string& text) {
    if (why) *why = text;
    return std::nullopt;
  };
  if (!m.allFinite()) return refuse("it has non-finite entries");
  if (std::abs(m(3, 0)) > tolerance || std::abs(m(3, 1)) > tolerance || std::abs(m(3, 2)) > tolerance ||
      std::abs(m(3, 3) - 1.0) > tolerance) {
    std::ostringstream os;
    os << "its last row is (" << m(3, 0) << " " << m(3, 1) << " " << m(3, 2) << " " << m(3, 3)
       << "), expected (0 0 0 1)";
    return refuse(os.str());
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double orthogonality_error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality_error > tolerance) {
    std::ostringstream os;
    os << "it is not orthonormal (|R^t R - I| = " << orthogonality_error << ")";
    return refuse(os.str());
  }
  if (r.determinant() < 0.0) return refuse("it is a reflection (determinant -1)");
  return RigidTransform(r, m.topRightCorner<3, 1>());
}

Eigen::Matrix4d RigidTransform::matrix() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation_;
  m.topRightCorner<3, 1>() = translation_m_;
  return m;
}

RigidTransform RigidTransform::operator*(const RigidTransform& rhs) const {
  return RigidTransform(rotation_ * rhs.rotation_, rotation_ * rhs.translation_m_ + translation_m_);
}

RigidTransform RigidTransform::inverse() const {
  const Eigen::Matrix3d rt = rotation_.transpose();
  return RigidTransform(rt, -(rt * translation_m_));
}

Eigen::Vector3d RigidTransform::apply(const Eigen::Vector3d& point_m) const {
  return rotation_ * point_m + translation_m_;
}

double RigidTransform::rotation_angle_rad() const {
  // trace R = 1 + 2 cos(angle); clamp against rounding just outside [-1, 1].
  const double c = std::clamp((rotation_.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

bool RigidTransform::is_approx(const RigidTransform& other, double tolerance) const {
  return (rotation_ - other.rotation_).cwiseAbs().maxCoeff() <= tolerance &&
         (translation_m_ - other.translation_m_).cwiseAbs().maxCoeff() <= tolerance;
}

}  // namespace agarre::vision
