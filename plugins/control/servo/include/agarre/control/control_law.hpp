// The control law filter (thesis §6.5.3, eqs. 6.32-6.35): from the feature points in both images
// and their target, the velocity screw of the end effector that moves the points to the target.
//
//   features (current points, both images) --+
//   target   (s*, depths, feasibility)     --+--> [ControlLaw] --> command (end-effector screw)
//   calibration, params (parameters)                          \--> status, error, rank, null space
//
// Each step: s from the pixels (6.2-6.4), s̄ (6.33), e = s̄ - s*, and the command
//   ^e v = λ L_s^† (s̄ - s*)
// with L_s the thesis's matrix (6.28, 6.23 / 6.30) at the target (6.24). The thesis writes
// ṙ = -λ L_s^† (s̄ - s*) (6.34); because its L_s describes the object moving relative to the
// camera, that ṙ is the object's velocity relative to the end effector, and the end effector
// must move with its opposite (docs/control.md, "Sign convention"). L_s and its pseudo-inverse
// depend only on the target and are recomputed when the target changes.
//
// Six d.o.f. with the grasp points alone: the rotation about the target grasp line is removed
// from the controlled screws before inverting (L_s^† = B (L_s B)^†, B orthogonal to it). With an
// exact calibration this is the thresholded pseudo-inverse itself (L_s has that null vector);
// with a rough one the two cameras' estimates disagree, the singular value of that rotation is
// small but not below any threshold, and dividing by it would command large rotations about the
// grasp line. With extra points all six are controlled.
//
// No allocation per step; not thread-safe (one law per control loop).
#pragma once

#include <string>

#include "agarre/control/control_law_params.hpp"
#include "agarre/control/interaction_matrix.hpp"
#include "agarre/control/pseudo_inverse.hpp"
#include "agarre/control/servo_monitor.hpp"
#include "agarre/control/servo_target.hpp"
#include "agarre/control/visual_features.hpp"
#include "agarre/vision/stereo_calibration.hpp"

namespace agarre::control {

enum class ServoStatus {
  running,            // moving towards the target
  converged,          // error below the threshold for the configured cycles
  diverging,          // error growing for the configured cycles (the command is still given)
  infeasible_target,  // the target generator found the target infeasible: zero command
  invalid_target,     // no usable target (count mismatch, depth <= 0, NaN): zero command
  features_lost,      // a feature point is missing, not finite or off its image: zero command
};
const char* to_string(ServoStatus status);

struct ControlOutput {
  ServoStatus status = ServoStatus::invalid_target;
  std::string reason;  // a sentence for every status but running and converged
  // ^e v: the command for the end effector, in its frame (Vx, Vy, Vz, ωx, ωy, ωz); for the four
  // d.o.f. ωx = ωy = 0. Zero unless status is running, converged or diverging.
  Twist command = Twist::Zero();
  bool speed_limited = false;
  bool acceleration_limited = false;
  double gain = 0.0;               // λ used this step
  double max_error_px = 0.0;       // largest point-to-target distance in either image
  double error_inf_norm = 0.0;     // ||s̄ - s*||∞, normalised coordinates
  double task_inf_norm = 0.0;      // ||e||∞ of the task function e = L_s^† (s̄ - s*) (eq. 6.32)
  int rank = 0;                    // of L_s (4 or 6 when every controlled d.o.f. is observable)
  double condition_number = 1.0;   // of L_s, over the kept singular values
  // The unobservable screws of the end effector (null space of L_s): the first
  // unobservable_count columns, unit norm, (V, ω) in the end-effector frame. With the two
  // grasp points in six d.o.f. it is the rotation about the grasp line.
  int unobservable_count = 0;
  Eigen::Matrix<double, 6, 6> unobservable = Eigen::Matrix<double, 6, 6>::Zero();
};

class ControlLaw final {
 public:
  // Throws std::invalid_argument with validation_error(params), or when the calibration has no
  // camera configuration (^cT_e of both cameras, §4.1.2) or an unusable head.
  ControlLaw(vision::StereoCalibration calibration, ControlLawParams params);
  ControlLaw(const ControlLaw&) = delete;
  ControlLaw& operator=(const ControlLaw&) = delete;

  const ControlOutput& step(const ServoFeatures& features, const ServoTarget& target);
  // Forgets s(t-1), the last command and the monitor's history (a new approach starts).
  void reset();

  const ControlOutput& output() const { return output_; }
  const ControlLawParams& params() const { return params_; }
  const vision::StereoCalibration& calibration() const { return calibration_; }

 private:
  void prepare_target(const ServoTarget& target);
  void prepare_four_dof(int point_count);
  void prepare_six_dof(const ServoTarget& target);
  void stop(ServoStatus status, std::string reason);
  double max_pixel_error(const ServoFeatures& features, const ServoTarget& target) const;

  vision::StereoCalibration calibration_;
  ControlLawParams params_;
  ServoMonitor monitor_;
  // The target's points where L_s is evaluated (eq. 6.24), per camera.
  std::array<PointAtDepth, kMaxFeaturePoints> left_at_target_{};
  std::array<PointAtDepth, kMaxFeaturePoints> right_at_target_{};
  StackedMatrix<4> interaction4_;
  StackedMatrix<6> interaction6_;
  StackedMatrix<5> restricted6_;  // L_s^6 B: the 6-d.o.f. matrix on the screws B orthogonal to the grasp line's rotation
  PseudoInverse<4> inverse4_;
  PseudoInverse<5> inverse5_;
  PseudoInverse<6> inverse6_;
  // L_s^† as a map from s̄ - s* to the six components of the screw (zero rows for ωx, ωy in
  // four d.o.f.).
  PseudoInverseMatrix<6> command_matrix_;
  ServoTarget prepared_target_;  // the target L_s and L_s^† were computed for
  bool has_prepared_target_ = false;
  FeatureVector target_features_;   // s*
  FeatureVector features_;          // s(t)
  FeatureVector previous_features_; // s(t-1)
  bool has_previous_features_ = false;
  FeatureVector error_;             // s̄ - s*
  Twist previous_command_ = Twist::Zero();
  ControlOutput output_;
};

}  // namespace agarre::control
