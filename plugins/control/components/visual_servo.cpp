// control.visual_servo: the visual-servoing control law of the grasp execution (thesis §6.3.2,
// §6.5, eqs. 6.32-6.35) in four or six d.o.f.: the velocity screw of the end effector that
// brings the grasp points seen in both images to their target.
//
//                   +----------------------+
//   left_grasp  --->|                      |--> velocity      vector<double> [vx vy vz wx wy wz] m/s, rad/s
//   right_grasp --->| control.visual_servo |--> error         vector<double> [du1 dv1 du2 dv2 (left) ... (right)] px
//   target      --->|                      |--> max_error_px  double px
//                   +----------------------+--> status        string "<status>: <sentence>"
// Signals: converged, diverging, infeasible, lost, each raised at most once per episode.
//
// The velocity is the screw (V, ω) of the end effector, in the END-EFFECTOR frame (the frame of
// the cameras' configurations ^cT_e), V in m/s, ω in rad/s: ^e v = λ L_s^† (s̄ - s*), the opposite
// of the thesis's ṙ (docs/control.md, "Sign convention"). In four d.o.f. ωx = ωy = 0. It is
// written whenever a target is present, zero when the law stops (infeasible target, invalid
// target, features lost); absent without a target (nothing to servo to).
//
// The error is the current grasp points minus their targets, in pixels, in the order of s (eq.
// 6.1): point 1 then point 2 in the left image, then the same in the right image; max_error_px is
// the largest point-to-target distance in either image (what `converged_error_px` is compared to).
//
// An episode is the servoing to one target: it begins with the first cycle of a target that
// differs from the last one (another value or another computation of the generator) and after
// start(). In it, `converged` is raised when the error has stayed below converged_error_px for
// converged_cycles cycles, `diverging` when it has grown for diverging_cycles cycles (the command
// is still given), `infeasible` when the target is infeasible (zero command) and `lost` when a
// grasp point is missing, not finite or off its image (zero command). Without a target for
// lost_after_s (the generator has no grasp seen in both images: the object left the view, its
// perception or its stereo translation fails), `lost` is raised too, once per such spell: a
// sequencer re-acquires the object instead of waiting for its state's timeout. The spell's clock
// starts again when the component steps after a pause (its behavior was inactive).
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "agarre/control/calibration_choice.hpp"
#include "agarre/control/control_law.hpp"
#include "agarre/control/port_types.hpp"
#include "agarre/failure_log.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/plugin.hpp"
#include "agarre/text/fixed.hpp"

namespace agarre::control {
namespace {

using text::fixed;

constexpr double kDefaultPeriodS = 0.04;  // until the task's period is known (period_s = 0)

vision::Pixel pixel(const cv::Point2d& p) { return {p.x, p.y}; }

class VisualServo final : public Component {
 public:
  VisualServo() {
    declare_parameter("dof", dof_, 4,
                      "Controlled degrees of freedom of the end effector: 4 (Vx, Vy, Vz, ωz; the thesis's law, the "
                      "image planes kept parallel to the object plane, eq. 6.5) or 6 (eq. 6.6)")
        .range(4, 6);
    declare_parameter("gain", params_.gain, 0.5, "λ of the proportional law (eq. 6.34), when adaptive_gain is off")
        .range(1e-6, 1e3)
        .units("1/s");
    declare_parameter("adaptive_gain", adaptive_, false,
                      "Use the adaptive gain λ(x) = a exp(-b x) + c (ViSP's vpAdaptiveGain, x = ||e||∞ of the task "
                      "function) instead of the constant gain");
    declare_parameter("gain_at_zero", adaptive_gain_.gain_at_zero, 4.0, "adaptive_gain: λ(0), the gain at the target")
        .range(1e-6, 1e3)
        .units("1/s");
    declare_parameter("gain_at_infinity", adaptive_gain_.gain_at_infinity, 0.4,
                      "adaptive_gain: λ(∞), the gain far from the target; at most gain_at_zero")
        .range(1e-6, 1e3)
        .units("1/s");
    declare_parameter("slope_at_zero", adaptive_gain_.slope_at_zero, 30.0,
                      "adaptive_gain: λ'(0), the slope of λ(x) at x = 0")
        .range(1e-6, 1e6)
        .units("1/s per normalised unit");
    declare_parameter("smooth_features", params_.smooth_features, true,
                      "Average the features of this cycle and the last, s̄ = (s(t) + s(t-1)) / 2 (eq. 6.33)");
    declare_parameter("singular_value_threshold", params_.singular_value_threshold, 1e-6,
                      "Singular values of L_s below this fraction of the largest are dropped from its pseudo-inverse "
                      "(eq. 6.21)")
        .range(1e-15, 0.5);
    declare_parameter("period_s", period_s_, 0.0, "Control period for the acceleration limits; 0: the task's period")
        .range(0.0, 10.0)
        .units("s");
    VelocityLimits& limits = params_.limits;
    declare_parameter("max_linear_speed_m_s", limits.max_linear_speed_m_s, 0.0,
                      "Largest |V| commanded (the whole screw is scaled); 0: no limit")
        .range(0.0, 100.0)
        .units("m/s");
    declare_parameter("max_angular_speed_rad_s", limits.max_angular_speed_rad_s, 0.0,
                      "Largest |ω| commanded (the whole screw is scaled); 0: no limit")
        .range(0.0, 100.0)
        .units("rad/s");
    declare_parameter("max_linear_acceleration_m_s2", limits.max_linear_acceleration_m_s2, 0.0,
                      "Largest change of V from one command to the next, per second; 0: no limit")
        .range(0.0, 1e4)
        .units("m/s^2");
    declare_parameter("max_angular_acceleration_rad_s2", limits.max_angular_acceleration_rad_s2, 0.0,
                      "Largest change of ω from one command to the next, per second; 0: no limit")
        .range(0.0, 1e4)
        .units("rad/s^2");
    ConvergenceCriteria& convergence = params_.convergence;
    declare_parameter("converged_error_px", convergence.converged_error_px, 0.5,
                      "Convergence threshold: every grasp point within this distance of its target in both images, for "
                      "converged_cycles cycles")
        .range(1e-6, 1e4)
        .units("px");
    declare_parameter("converged_cycles", convergence.converged_cycles, 5,
                      "Cycles in a row below converged_error_px before converged is signalled")
        .range(1, 100000)
        .units("cycles");
    declare_parameter("diverging_cycles", convergence.diverging_cycles, 10,
                      "Cycles in a row of a growing error before diverging is signalled")
        .range(1, 100000)
        .units("cycles");
    declare_parameter("diverging_min_growth", convergence.diverging_min_growth, 1e-3,
                      "Growth of the error, as a fraction of it, that counts as growing for diverging_cycles")
        .range(0.0, 10.0);
    declare_parameter("settled_error_px", convergence.settled_error_px, 0.0,
                      "Also converged when the error is below this and has not decreased by settled_improvement_px "
                      "for settled_cycles cycles (a rough calibration leaves a floor above converged_error_px); 0: off")
        .range(0.0, 1e4)
        .units("px");
    declare_parameter("settled_cycles", convergence.settled_cycles, 50,
                      "settled_error_px: cycles without improvement before converged is signalled")
        .range(1, 100000)
        .units("cycles");
    declare_parameter("settled_improvement_px", convergence.settled_improvement_px, 0.5,
                      "settled_error_px: a decrease of the best error by less than this is no improvement")
        .range(0.0, 1e4)
        .units("px");
    declare_parameter("calibration", calibration_, std::string(),
                      "Stereo head calibration (agarre stereo XML) with the cameras' configurations ^lT_e and ^rT_e; "
                      "empty: the simulated head of sim_stereo_head.xml");
    declare_parameter("lost_after_s", lost_after_s_, 0.0,
                      "Raise 'lost' after this long without a target (no grasp seen in both images); 0: never")
        .range(0.0, 1e6)
        .units("s");
  }

  Status configure() override {
    if (dof_ != 4 && dof_ != 6) return Status::refuse("parameter 'dof' must be 4 or 6, got " + std::to_string(dof_));
    params_.dof = dof_ == 6 ? DofMode::six : DofMode::four;
    params_.adaptive_gain.reset();
    if (adaptive_) params_.adaptive_gain = adaptive_gain_;
    params_.period_s = period_s_ > 0.0 ? period_s_ : kDefaultPeriodS;
    if (const std::string e = validation_error(params_); !e.empty()) return Status::refuse("bad parameters: " + e);
    CalibrationChoice choice = choose_calibration(calibration_, true);
    if (!choice.calibration) return Status::refuse("parameter 'calibration': " + choice.error);
    calibration_model_ = std::move(*choice.calibration);
    try {
      law_ = std::make_unique<ControlLaw>(calibration_model_, params_);
    } catch (const std::invalid_argument& e) {
      return Status::refuse(e.what());
    }
    return Status::success();
  }

  Status start() override {
    law_->reset();
    last_step_s_.reset();
    has_episode_ = false;
    raised_ = {};
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    watch_for_targets(ctx);
    const GraspTarget* target = target_.get();
    if (target == nullptr) {
      if (has_episode_) law_->reset();  // the approach is interrupted; it starts afresh
      has_episode_ = false;
      status_.write() = "no_target: no target this cycle; no command";
      report_missing_target(ctx);
      return;
    }
    follow_period(ctx.period_s());
    if (!has_episode_ || !(*target == episode_target_)) {
      episode_target_ = *target;  // a new episode: its signals may be raised again
      has_episode_ = true;
      raised_ = {};
    }
    const grasp::SelectedGrasp* left = left_grasp_.get();
    const grasp::SelectedGrasp* right = right_grasp_.get();
    const double time_s = left != nullptr ? left_grasp_.stamp().time_s : ctx.time_s();
    if (left == nullptr || right == nullptr) {
      law_->reset();
      velocity_.write_at(time_s).assign(6, 0.0);
      std::string& line = status_.write_at(time_s);
      line = std::string("features_lost: input '") + (left == nullptr ? "left_grasp" : "right_grasp") +
             "' has no grasp this cycle; zero command";
      raise_once(ctx, raised_.lost, signal::lost, line);
      failures_.failed(line);
      return;
    }
    const ServoFeatures features =
        ServoFeatures::grasp({pixel(left->point1), pixel(right->point1)}, {pixel(left->point2), pixel(right->point2)});
    const ControlOutput& out = law_->step(features, target->servo);
    write_outputs(features, *target, out, time_s);
    report(ctx, *target, out);
  }

 private:
  // The no-target clock: restarted by a target and by a step after a pause (more than two periods
  // since the last step: the behavior was inactive, its approach starts now).
  void watch_for_targets(const StepContext& ctx) {
    const double now = ctx.time_s();
    const double period = ctx.period_s() > 0.0 ? ctx.period_s() : kDefaultPeriodS;
    const bool resumed = !last_step_s_ || now - *last_step_s_ > 2.5 * period;
    last_step_s_ = now;
    if (resumed || target_.get() != nullptr) {
      since_target_s_ = now;
      lost_without_target_ = false;
    }
  }

  void report_missing_target(const StepContext& ctx) {
    if (lost_after_s_ <= 0.0 || lost_without_target_) return;
    const double waited = ctx.time_s() - since_target_s_;
    if (waited + 1e-9 < lost_after_s_) return;
    lost_without_target_ = true;
    ctx.raise(signal::lost, "no target for " + fixed(waited, 2) +
                                " s: the target generator has no grasp seen in both images");
  }

  // period_s = 0 follows the task's period; the law is rebuilt when it changes (once, normally).
  void follow_period(double task_period_s) {
    if (period_s_ > 0.0 || !(task_period_s > 0.0) || task_period_s == law_->params().period_s) return;
    params_.period_s = task_period_s;
    law_ = std::make_unique<ControlLaw>(calibration_model_, params_);
  }

  void write_outputs(const ServoFeatures& features, const GraspTarget& target, const ControlOutput& out,
                     double time_s) {
    std::vector<double>& velocity = velocity_.write_at(time_s);
    velocity.resize(6);
    for (int i = 0; i < 6; ++i) velocity[static_cast<std::size_t>(i)] = out.command(i);
    std::vector<double>& error = error_.write_at(time_s);
    const int points = features.point_count;
    error.resize(static_cast<std::size_t>(4 * points));
    for (int i = 0; i < points; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const StereoPixel& now = features.points[k];
      const StereoPixel& goal = target.servo.points[k].pixels;  // zero beyond the target's count
      const auto left_at = static_cast<std::size_t>(2 * i);
      const auto right_at = static_cast<std::size_t>(2 * points + 2 * i);
      error[left_at] = now.left.u_px - goal.left.u_px;
      error[left_at + 1] = now.left.v_px - goal.left.v_px;
      error[right_at] = now.right.u_px - goal.right.u_px;
      error[right_at + 1] = now.right.v_px - goal.right.v_px;
    }
    max_error_px_.write_at(time_s) = out.max_error_px;
    std::string& line = status_.write_at(time_s);
    line.assign(to_string(out.status));
    line += ": ";
    if (out.status == ServoStatus::running || out.status == ServoStatus::converged ||
        out.status == ServoStatus::diverging) {
      line += "error " + fixed(out.max_error_px, 3) + " px, gain " + fixed(out.gain, 3) + " /s, |V| " +
              fixed(out.command.head<3>().norm(), 4) + " m/s, |ω| " + fixed(out.command.tail<3>().norm(), 4) +
              " rad/s, rank " + std::to_string(out.rank);
      if (out.unobservable_count > 0)
        line += " (" + std::to_string(out.unobservable_count) +
                " unobservable direction(s): the rotation about the grasp line with the grasp points alone)";
      if (out.speed_limited) line += ", speed limited";
      if (out.acceleration_limited) line += ", acceleration limited";
      if (!out.reason.empty()) line += "; " + out.reason;
    } else {
      line += out.reason;
      if (out.status == ServoStatus::infeasible_target && !target.reasons.empty()) line += ": " + target.reasons;
      line += "; zero command";
    }
  }

  void report(const StepContext& ctx, const GraspTarget& target, const ControlOutput& out) {
    const std::string& line = status_.last();
    switch (out.status) {
      case ServoStatus::running:
        failures_.succeeded();
        break;
      case ServoStatus::converged:
        raise_once(ctx, raised_.converged, signal::converged, line);
        failures_.succeeded();
        break;
      case ServoStatus::diverging:
        raise_once(ctx, raised_.diverging, kDiverging, line);
        failures_.failed("diverging");
        break;
      case ServoStatus::infeasible_target:
        raise_once(ctx, raised_.infeasible, signal::infeasible, target.reasons.empty() ? out.reason : target.reasons);
        failures_.failed(line);
        break;
      case ServoStatus::features_lost:
        raise_once(ctx, raised_.lost, signal::lost, out.reason);
        failures_.failed(line);
        break;
      case ServoStatus::invalid_target:
        failures_.failed(line);
        break;
    }
  }

  static void raise_once(const StepContext& ctx, bool& raised, std::string_view name, std::string_view detail) {
    if (raised) return;
    raised = true;
    ctx.raise(name, detail);
  }

  static constexpr std::string_view kDiverging = "diverging";

  Input<grasp::SelectedGrasp>& left_grasp_ = declare_input<grasp::SelectedGrasp>(
      "left_grasp", "The grasp on the left image: its point1 and point2 are the current grasp points (px)");
  Input<grasp::SelectedGrasp>& right_grasp_ = declare_input<grasp::SelectedGrasp>(
      "right_grasp", "The same grasp on the right image, point1 and point2 matching the left ones");
  Input<GraspTarget>& target_ =
      declare_input<GraspTarget>("target", "The target of the grasp points (control.target_generator's 'target')");
  Output<std::vector<double>>& velocity_ = declare_output<std::vector<double>>(
      "velocity",
      "The velocity screw of the end effector in its own frame [vx vy vz wx wy wz] (m/s, rad/s); zero when "
      "the law stops; absent without a target");
  Output<std::vector<double>>& error_ = declare_output<std::vector<double>>(
      "error", "Grasp points minus their targets (px), as s of eq. 6.1: [du1 dv1 du2 dv2] left, then right");
  Output<double>& max_error_px_ = declare_output<double>(
      "max_error_px", "The largest distance of a grasp point to its target in either image (px)");
  Output<std::string>& status_ = declare_output<std::string>(
      "status",
      "running, converged, diverging, infeasible_target, invalid_target, features_lost or no_target, then "
      "': ' and a sentence");

  int dof_ = 4;
  bool adaptive_ = false;
  AdaptiveGain adaptive_gain_;
  double period_s_ = 0.0;
  std::string calibration_;
  ControlLawParams params_;
  vision::StereoCalibration calibration_model_;
  std::unique_ptr<ControlLaw> law_;
  double lost_after_s_ = 0.0;
  std::optional<double> last_step_s_;
  double since_target_s_ = 0.0;
  bool lost_without_target_ = false;
  bool has_episode_ = false;
  GraspTarget episode_target_;  // the target of the episode under way
  struct Raised {
    bool converged = false, diverging = false, infeasible = false, lost = false;
  } raised_;
  FailureLog failures_{*this};
};

}  // namespace
}  // namespace agarre::control

AGARRE_COMPONENT(agarre::control::VisualServo, "control.visual_servo",
                 "Visual-servoing control law of the grasp execution (thesis §6.5), 4 or 6 d.o.f.: the end effector's "
                 "velocity screw that brings the grasp points to their target in both images.")
