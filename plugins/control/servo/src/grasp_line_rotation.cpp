#include "agarre/control/grasp_line_rotation.hpp"

#include <Eigen/Geometry>
#include <Eigen/Householder>
#include <Eigen/QR>

namespace agarre::control {

Twist rotation_about_line(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d d = p2 - p1;
  if (!(d.norm() > 0.0)) return Twist::Zero();
  const Eigen::Vector3d w = d.normalized();
  Twist screw;
  screw << p1.cross(w), w;
  return screw.normalized();
}

Eigen::Matrix<double, 6, 5> orthogonal_complement(const Twist& direction) {
  // The Householder reflection taking `direction` to e1 is orthogonal: its last five columns
  // span the complement.
  const Eigen::HouseholderQR<Twist> qr(direction);
  const Eigen::Matrix<double, 6, 6> q = qr.householderQ();
  return q.rightCols<5>();
}

}  // namespace agarre::control
