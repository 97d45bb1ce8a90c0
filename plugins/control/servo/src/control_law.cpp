#include "agarre/control/control_law.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agarre/control/grasp_line_rotation.hpp"

namespace agarre::control {

const char* to_string(ServoStatus status) {
  switch (status) {
    case ServoStatus::running:
      return "running";
    case ServoStatus::converged:
      return "converged";
    case ServoStatus::diverging:
      return "diverging";
    case ServoStatus::infeasible_target:
      return "infeasible_target";
    case ServoStatus::invalid_target:
      return "invalid_target";
    case ServoStatus::features_lost:
      return "features_lost";
  }
  return "unknown";
}

namespace {

vision::StereoCalibration checked(vision::StereoCalibration calibration, const ControlLawParams& params) {
  if (std::string e = validation_error(params); !e.empty()) throw std::invalid_argument("control law: " + e);
  if (!calibration.has_configuration()) {
    throw std::invalid_argument(
        "control law: the calibration has no camera configuration (^cT_e of both cameras, §4.1.2); the law "
        "needs it to express the command in the end-effector frame");
  }
  if (const auto problems = calibration.head.problems(); !problems.empty()) {
    throw std::invalid_argument("control law: unusable stereo head: " + problems.front());
  }
  return calibration;
}

}  // namespace

ControlLaw::ControlLaw(vision::StereoCalibration calibration, ControlLawParams params)
    : calibration_(checked(std::move(calibration), params)),
      params_(std::move(params)),
      monitor_(params_.convergence),
      inverse4_(params_.singular_value_threshold),
      inverse5_(params_.singular_value_threshold),
      inverse6_(params_.singular_value_threshold) {}

void ControlLaw::reset() {
  has_previous_features_ = false;
  previous_command_.setZero();
  monitor_.reset();
}

void ControlLaw::stop(ServoStatus status, std::string reason) {
  output_.status = status;
  output_.reason = std::move(reason);
  output_.command.setZero();
  output_.speed_limited = output_.acceleration_limited = false;
  reset();  // the next approach starts afresh: no stale s(t-1) nor velocity history
}

void ControlLaw::prepare_target(const ServoTarget& target) {
  const int n = target.point_count;
  const vision::StereoHead& head = calibration_.head;
  target_features_.resize(4 * n);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const ServoTargetPoint& p = target.points[k];
    const Eigen::Vector2d xl = head.left.normalised(p.pixels.left);
    const Eigen::Vector2d xr = head.right.normalised(p.pixels.right);
    target_features_.segment<2>(2 * i) = xl;
    target_features_.segment<2>(2 * n + 2 * i) = xr;
    left_at_target_[k] = {xl.x(), xl.y(), p.left_depth_m};  // eq. 6.24: at the target
    right_at_target_[k] = {xr.x(), xr.y(), p.right_depth_m};
  }
  output_.unobservable.setZero();
  if (params_.dof == DofMode::four) {
    prepare_four_dof(n);
  } else {
    prepare_six_dof(target);
  }
  prepared_target_ = target;
  has_prepared_target_ = true;
}

void ControlLaw::prepare_four_dof(int n) {
  stereo_interaction_matrix(left_at_target_.data(), right_at_target_.data(), n, *calibration_.left_configuration,
                            *calibration_.right_configuration, interaction4_);
  const auto& r = inverse4_.compute(interaction4_);
  // (Vx, Vy, Vz, ωz) -> (Vx, Vy, Vz, 0, 0, ωz)
  command_matrix_.setZero(6, interaction4_.rows());
  const int rows_of[4] = {0, 1, 2, 5};
  for (int k = 0; k < 4; ++k) command_matrix_.row(rows_of[k]) = r.pseudo_inverse.row(k);
  output_.rank = r.rank;
  output_.condition_number = r.condition_number();
  output_.unobservable_count = 4 - r.rank;
  for (int k = 0; k < output_.unobservable_count; ++k) {
    for (int j = 0; j < 4; ++j) output_.unobservable(rows_of[j], k) = r.null_space(j, k);
  }
}

void ControlLaw::prepare_six_dof(const ServoTarget& target) {
  const int n = target.point_count;
  const vision::CameraConfiguration& lc = *calibration_.left_configuration;
  const vision::CameraConfiguration& rc = *calibration_.right_configuration;
  stereo_interaction_matrix(left_at_target_.data(), right_at_target_.data(), n, lc, rc, interaction6_);
  if (n > kGraspPointCount) {
    const auto& r = inverse6_.compute(interaction6_);
    command_matrix_ = r.pseudo_inverse;
    output_.rank = r.rank;
    output_.condition_number = r.condition_number();
    output_.unobservable_count = 6 - r.rank;
    output_.unobservable.leftCols(output_.unobservable_count) = r.null_space.leftCols(output_.unobservable_count);
    return;
  }
  // The target grasp points in the end-effector frame, as the two cameras place them (they
  // disagree when the calibration is rough); the rotation about their mean line is unobservable.
  std::array<Eigen::Vector3d, 2> in_e;
  for (std::size_t i = 0; i < 2; ++i) {
    const PointAtDepth& l = left_at_target_[i];
    const PointAtDepth& r = right_at_target_[i];
    in_e[i] = 0.5 * (lc.to_end_effector(l.depth_m * Eigen::Vector3d(l.x, l.y, 1.0)) +
                     rc.to_end_effector(r.depth_m * Eigen::Vector3d(r.x, r.y, 1.0)));
  }
  const Twist about_grasp_line = rotation_about_line(in_e[0], in_e[1]);
  const Eigen::Matrix<double, 6, 5> basis = orthogonal_complement(about_grasp_line);
  restricted6_.noalias() = interaction6_ * basis;
  const auto& r = inverse5_.compute(restricted6_);
  command_matrix_.noalias() = basis * r.pseudo_inverse;  // L_s^† = B (L_s B)^†
  output_.rank = r.rank;
  output_.condition_number = r.condition_number();
  output_.unobservable_count = 6 - r.rank;
  output_.unobservable.col(0) = about_grasp_line;
  for (int k = 1; k < output_.unobservable_count; ++k) output_.unobservable.col(k) = basis * r.null_space.col(k - 1);
}

double ControlLaw::max_pixel_error(const ServoFeatures& features, const ServoTarget& target) const {
  double worst = 0.0;
  for (int i = 0; i < features.point_count; ++i) {
    const StereoPixel& s = features.points[static_cast<std::size_t>(i)];
    const StereoPixel& t = target.points[static_cast<std::size_t>(i)].pixels;
    worst = std::max({worst, std::hypot(s.left.u_px - t.left.u_px, s.left.v_px - t.left.v_px),
                      std::hypot(s.right.u_px - t.right.u_px, s.right.v_px - t.right.v_px)});
  }
  return worst;
}

const ControlOutput& ControlLaw::step(const ServoFeatures& features, const ServoTarget& target) {
  if (!target.feasible) {
    stop(ServoStatus::infeasible_target, "the target is infeasible (target generator, §6.4.4): not moving");
    return output_;
  }
  if (std::string why = invalid_target_reason(target, features.point_count); !why.empty()) {
    stop(ServoStatus::invalid_target, std::move(why));
    return output_;
  }
  if (std::string why = lost_feature_reason(calibration_.head, features); !why.empty()) {
    stop(ServoStatus::features_lost, std::move(why));
    return output_;
  }
  if (!has_prepared_target_ || !(target == prepared_target_)) {
    if (has_prepared_target_) reset();  // a new target: a new approach
    prepare_target(target);
  }

  normalised_features(calibration_.head, features, features_);  // s(t), eqs. 6.2-6.4
  if (params_.smooth_features && has_previous_features_) {
    error_ = 0.5 * (features_ + previous_features_) - target_features_;  // s̄(t) - s*, eq. 6.33
  } else {
    error_ = features_ - target_features_;
  }
  previous_features_ = features_;
  has_previous_features_ = true;

  output_.error_inf_norm = error_.lpNorm<Eigen::Infinity>();
  const Twist task = command_matrix_ * error_;  // e(t) = L_s^† (s̄ - s*), eq. 6.32
  output_.task_inf_norm = task.lpNorm<Eigen::Infinity>();
  output_.gain = params_.adaptive_gain ? params_.adaptive_gain->at(output_.task_inf_norm) : params_.gain;
  // ^e v = -ṙ = λ e(t): the thesis's ṙ = -λ e(t) (6.34) is the object's motion relative to the
  // end effector; the end effector moves with its opposite.
  const Twist raw = output_.gain * task;
  const LimitedTwist limited = limit_twist(raw, previous_command_, params_.limits, params_.period_s);
  output_.command = limited.twist;
  output_.speed_limited = limited.speed_limited;
  output_.acceleration_limited = limited.acceleration_limited;
  previous_command_ = output_.command;

  output_.max_error_px = max_pixel_error(features, target);
  output_.reason.clear();
  switch (monitor_.update(output_.max_error_px)) {
    case ErrorTrend::approaching:
      output_.status = ServoStatus::running;
      break;
    case ErrorTrend::converged:
      output_.status = ServoStatus::converged;
      if (monitor_.settled())
        output_.reason = "settled: the error has not decreased for " +
                         std::to_string(monitor_.cycles_without_improvement()) + " cycles (now " +
                         std::to_string(output_.max_error_px) + " px)";
      break;
    case ErrorTrend::diverging:
      output_.status = ServoStatus::diverging;
      output_.reason = "the error has grown for " + std::to_string(monitor_.cycles_growing()) +
                       " cycles in a row (now " + std::to_string(output_.max_error_px) + " px)";
      break;
  }
  return output_;
}

}  // namespace agarre::control
