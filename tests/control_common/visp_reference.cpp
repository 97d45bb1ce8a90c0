#include "visp_reference.hpp"

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/core/vpVelocityTwistMatrix.h>
#include <visp3/visual_features/vpFeaturePoint.h>
#include <visp3/visual_features/vpGenericFeature.h>
#include <visp3/vs/vpAdaptiveGain.h>
#include <visp3/vs/vpServo.h>

#include <deque>

namespace agarre::control::visp_reference {

namespace {

vpHomogeneousMatrix to_visp(const Eigen::Matrix4d& m) {
  vpHomogeneousMatrix h;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) h[r][c] = m(r, c);
  return h;
}

vpMatrix to_visp(const Eigen::MatrixXd& m) {
  vpMatrix v(static_cast<unsigned>(m.rows()), static_cast<unsigned>(m.cols()));
  for (unsigned r = 0; r < v.getRows(); ++r)
    for (unsigned c = 0; c < v.getCols(); ++c) v[r][c] = m(r, c);
  return v;
}

Eigen::MatrixXd from_visp(const vpMatrix& v) {
  Eigen::MatrixXd m(v.getRows(), v.getCols());
  for (unsigned r = 0; r < v.getRows(); ++r)
    for (unsigned c = 0; c < v.getCols(); ++c) m(r, c) = v[r][c];
  return m;
}

vpMatrix four_dof_selection() {
  vpMatrix s(6, 4, 0.0);
  s[0][0] = s[1][1] = s[2][2] = s[5][3] = 1.0;
  return s;
}

}  // namespace

Eigen::Matrix<double, 2, 6> point_interaction(double x, double y, double depth_m) {
  vpFeaturePoint f;
  f.buildFrom(x, y, depth_m);
  return from_visp(f.interaction());
}

Eigen::Matrix<double, 6, 6> velocity_twist(const Eigen::Matrix4d& c_T_e) {
  const vpVelocityTwistMatrix v(to_visp(c_T_e));
  Eigen::Matrix<double, 6, 6> m;
  for (unsigned r = 0; r < 6; ++r)
    for (unsigned c = 0; c < 6; ++c) m(r, c) = v[r][c];
  return m;
}

PseudoInverse pseudo_inverse(const Eigen::MatrixXd& a, double threshold) {
  vpMatrix ap;
  PseudoInverse out;
  out.rank = to_visp(a).pseudoInverse(ap, threshold);
  out.pseudo_inverse = from_visp(ap);
  return out;
}

struct StereoServo::State {
  vpServo task;
  std::deque<vpGenericFeature> current;  // addresses stay valid as features are added
  std::deque<vpGenericFeature> desired;
};

StereoServo::StereoServo(const StereoServoProblem& p) : state_(std::make_unique<State>()) {
  vpServo& task = state_->task;
  task.setServo(vpServo::EYEINHAND_L_cVe_eJe);
  task.setInteractionMatrixType(vpServo::CURRENT, vpServo::PSEUDO_INVERSE);
  task.set_cVe(vpVelocityTwistMatrix());
  vpMatrix identity;
  identity.eye(6);
  task.set_eJe(p.dofs == 4 ? four_dof_selection() : identity);
  if (p.adaptive) {
    task.setLambda(vpAdaptiveGain(p.gain_at_zero, p.gain_at_infinity, p.slope_at_zero));
  } else {
    task.setLambda(p.gain);
  }
  for (const CameraFeatures* camera : {&p.left, &p.right}) {
    const vpVelocityTwistMatrix c_V_e(to_visp(camera->c_T_e));
    for (std::size_t i = 0; i < camera->current.size(); ++i) {
      vpFeaturePoint at_target;
      at_target.buildFrom(camera->target[i].x(), camera->target[i].y(), camera->target_depth_m[i]);
      vpGenericFeature& s = state_->current.emplace_back(2);
      vpGenericFeature& s_star = state_->desired.emplace_back(2);
      s.set_s(camera->current[i].x(), camera->current[i].y());
      s_star.set_s(camera->target[i].x(), camera->target[i].y());
      s.setInteractionMatrix(at_target.interaction() * c_V_e);
      task.addFeature(s, s_star);
    }
  }
}

StereoServo::~StereoServo() = default;

Eigen::VectorXd StereoServo::compute_control_law() {
  const vpColVector v = state_->task.computeControlLaw();
  Eigen::VectorXd out(v.size());
  for (unsigned i = 0; i < v.size(); ++i) out(i) = v[i];
  return out;
}

}  // namespace agarre::control::visp_reference
