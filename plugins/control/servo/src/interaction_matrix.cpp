#include "agarre/control/interaction_matrix.hpp"

#include "agarre/control/velocity_twist.hpp"

namespace agarre::control {

Eigen::Matrix<double, 2, 4> point_interaction_4dof(const PointAtDepth& p) {
  const double inv_z = 1.0 / p.depth_m;
  Eigen::Matrix<double, 2, 4> l;
  l << inv_z, 0.0, -p.x * inv_z, -p.y,  // eq. 6.23
      0.0, inv_z, -p.y * inv_z, p.x;
  return l;
}

Eigen::Matrix<double, 2, 6> point_interaction_6dof(const PointAtDepth& p) {
  const double inv_z = 1.0 / p.depth_m;
  Eigen::Matrix<double, 2, 6> l;
  l << inv_z, 0.0, -p.x * inv_z, -p.x * p.y, 1.0 + p.x * p.x, -p.y,  // eq. 6.30
      0.0, inv_z, -p.y * inv_z, -1.0 - p.y * p.y, p.x * p.y, p.x;
  return l;
}

namespace {

// Columns (Vx, Vy, Vz, ωz) of a six-component screw.
Eigen::Matrix<double, 6, 4> four_dof_selection() {
  Eigen::Matrix<double, 6, 4> s = Eigen::Matrix<double, 6, 4>::Zero();
  s(0, 0) = s(1, 1) = s(2, 2) = s(5, 3) = 1.0;
  return s;
}

template <int Cols>
Eigen::Matrix<double, 6, Cols> camera_from_end_effector_columns(const vision::CameraConfiguration& c) {
  if constexpr (Cols == 6) {
    return end_effector_to_camera_twist(c);
  } else {
    return end_effector_to_camera_twist(c) * four_dof_selection();
  }
}

template <int Cols>
void stack(const PointAtDepth* left, const PointAtDepth* right, int n, const vision::CameraConfiguration& lc,
           const vision::CameraConfiguration& rc, StackedMatrix<Cols>& out) {
  out.resize(4 * n, Cols);
  const Eigen::Matrix<double, 6, Cols> l_m_e = camera_from_end_effector_columns<Cols>(lc);
  const Eigen::Matrix<double, 6, Cols> r_m_e = camera_from_end_effector_columns<Cols>(rc);
  for (int i = 0; i < n; ++i) {
    out.template middleRows<2>(2 * i).noalias() = point_interaction_6dof(left[i]) * l_m_e;       // L_s^l ^lM_e
    out.template middleRows<2>(2 * n + 2 * i).noalias() = point_interaction_6dof(right[i]) * r_m_e;  // L_s^r ^rM_e
  }
}

}  // namespace

void stereo_interaction_matrix(const PointAtDepth* left, const PointAtDepth* right, int point_count,
                               const vision::CameraConfiguration& left_configuration,
                               const vision::CameraConfiguration& right_configuration, StackedMatrix<4>& out) {
  stack<4>(left, right, point_count, left_configuration, right_configuration, out);
}

void stereo_interaction_matrix(const PointAtDepth* left, const PointAtDepth* right, int point_count,
                               const vision::CameraConfiguration& left_configuration,
                               const vision::CameraConfiguration& right_configuration, StackedMatrix<6>& out) {
  stack<6>(left, right, point_count, left_configuration, right_configuration, out);
}

}  // namespace agarre::control
