// ViSP 3.5 as the reference for the control law (issue 6's peer check and benchmark), behind an
// interface of Eigen types only: ViSP's headers do not compile as C++20 with g++ 12 (template-id
// constructors in vpArray2D), so visp_reference.cpp is built as C++17 and nothing of ViSP leaks
// into the C++20 code that compares with it. Conventions are ViSP's: camera-motion interaction
// matrices, c_T_e maps end-effector coordinates to camera coordinates.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace agarre::control::visp_reference {

// vpFeaturePoint::buildFrom(x, y, Z).interaction()
Eigen::Matrix<double, 2, 6> point_interaction(double x, double y, double depth_m);
// vpVelocityTwistMatrix(c_T_e)
Eigen::Matrix<double, 6, 6> velocity_twist(const Eigen::Matrix4d& c_T_e);

struct PseudoInverse {
  Eigen::MatrixXd pseudo_inverse;
  unsigned rank = 0;
};
// vpMatrix::pseudoInverse(A+, threshold)
PseudoInverse pseudo_inverse(const Eigen::MatrixXd& a, double threshold);

// One camera of a stereo servoing problem: its c_T_e, and per point the current (x, y), the
// target (x*, y*) and Z* (the interaction matrix is taken at the target, thesis eq. 6.24).
struct CameraFeatures {
  Eigen::Matrix4d c_T_e = Eigen::Matrix4d::Identity();
  std::vector<Eigen::Vector2d> current;
  std::vector<Eigen::Vector2d> target;
  std::vector<double> target_depth_m;
};

struct StereoServoProblem {
  int dofs = 6;  // 6, or 4 for (Vx, Vy, Vz, ωz) through eJe
  double gain = 0.5;
  bool adaptive = false;  // vpAdaptiveGain(gain_at_zero, gain_at_infinity, slope_at_zero)
  double gain_at_zero = 4.0, gain_at_infinity = 0.4, slope_at_zero = 30.0;
  CameraFeatures left;
  CameraFeatures right;
};

// A vpServo (EYEINHAND_L_cVe_eJe, cVe = I, eJe = I or the 4-d.o.f. selection) whose features
// are one vpGenericFeature per point and camera, with interaction matrix L_point ^cV_e (vpServo
// holds a single cVe, so each camera's is folded into its features).
class StereoServo {
 public:
  explicit StereoServo(const StereoServoProblem& problem);
  ~StereoServo();
  StereoServo(const StereoServo&) = delete;
  StereoServo& operator=(const StereoServo&) = delete;

  // vpServo::computeControlLaw(): the end-effector screw (dofs components).
  Eigen::VectorXd compute_control_law();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace agarre::control::visp_reference
