// mission.final_close: completes the grasp from the target position of the approach, which stops
// short of the grasp (thesis §6.3.2), with the last visual estimate and the finger contact
// sensors (§7.3, future work): the two grasp points reconstructed from both images at the end of
// the approach (tracking.stereo_translate's `points`, in the left camera frame, with the tool
// pose they were seen from) give the grasp in the world (mission::plan_grasp); then
//   open     the fingers to the grasp width plus, each side, the margin and the lateral error,
//   above    the tool over the grasp centre, X_e along the grasp line, clearance_m above the top,
//   descend  to the fingertip height; a finger touching the table lightly stops it there, a
//            finger on anything else (it landed on the object) or pressing harder than
//            max_descent_force_n stops it at once (issue 24: with the arm such a finger was
//            pressed on the object at 146-558 N until the state's timeout), then
//   back_off up retry_rise_m, and
//   realign  wider and, from the second retry on, shifted along Y_e (mission::realign); down
//            again, at most max_descent_retries times,
//   close    with the gripper's force limit until both fingers press the object (holding) and
//            the fingers have stopped: signal `grasped`.
// A grasp that cannot be planned, fingers that close on nothing, or a finger that landed on the
// object on every try (after backing off): signal `missed`, saying where and how hard.
//
//   points, view_pose --->+----------------------+--> velocity        [vx vy vz wx wy wz] (e frame)
//   tcp_pose          --->| mission.final_close  |--> gripper         open/width/close command
//   holding           --->|                      |--> gripper_width_m the width for 'width'
//   table_contact     --->|                      |--> status
//   width_m           --->|                      |
//   left_force_n      --->|                      |
//   right_force_n     --->|                      |
//   touched           --->+----------------------+
// Connect `points` and `view_pose` (the tcp pose) with delay="1": the approach's behavior stops
// being stepped when this state begins, and a delayed input keeps its last cycle's values.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "agarre/control/calibration_choice.hpp"
#include "agarre/mission/descent.hpp"
#include "agarre/mission/grasp_plan.hpp"
#include "agarre/text/fixed.hpp"
#include "mission_component.hpp"

namespace agarre::mission {
namespace {

using text::fixed;

enum class Phase { open, above, descend, back_off, realign, close, done, failed };

// A finger that touches the object this close above the grasp height is down: the close starts
// (a finger against the object's side, not on its top).
constexpr double kDown_m = 0.0015;

// The tool at `offset` (in its own X_e, Y_e) from `pose`.
Eigen::Isometry3d shifted(const Eigen::Isometry3d& pose, const Eigen::Vector2d& offset_e_m) {
  Eigen::Isometry3d out = pose;
  out.translation() += pose.linear() * Eigen::Vector3d(offset_e_m.x(), offset_e_m.y(), 0.0);
  return out;
}

class FinalClose final : public Component {
 public:
  FinalClose() {
    declare_parameter("calibration", calibration_file_, std::string(),
                      "Stereo head calibration with the cameras' configurations (^lT_e); empty: the simulated head");
    declare_parameter("table_z_m", plan_params_.table_z_m, 0.0, "Height of the table top in the world frame").range(-10.0, 10.0).units("m");
    declare_parameter("fingertip_height_m", plan_params_.fingertip_height_m, 0.0025,
                      "Height of the fingertips above the table when closing (above the guard's lowest tcp, 2 mm)")
        .range(0.0, 0.1).units("m");
    declare_parameter("clearance_m", plan_params_.clearance_m, 0.03, "Height of the tcp above the object's top before the descent")
        .range(0.0, 0.5).units("m");
    declare_parameter("opening_margin_m", plan_params_.opening_margin_m, 0.004, "Opening beyond each grasp point")
        .range(0.0, 0.05).units("m");
    declare_parameter("lateral_error_m", plan_params_.lateral_error_m, 0.003,
                      "More opening beyond each grasp point: how far the fingers may be off the plan across the grasp line "
                      "(the stereo estimate with a rough calibration 2-2.5 mm, the arm's tracking under 0.3 mm); given up "
                      "where the gripper's largest opening would be exceeded")
        .range(0.0, 0.05).units("m");
    declare_parameter("max_opening_m", plan_params_.max_opening_m, 0.10, "The gripper's largest opening").range(0.001, 1.0).units("m");
    declare_parameter("max_linear_m_s", fast_.max_linear_m_s, 0.05, "Speed limit above the table").range(0.001, 2.0).units("m/s");
    declare_parameter("descent_m_s", slow_.max_linear_m_s, 0.015, "Speed limit of the descent").range(0.001, 1.0).units("m/s");
    declare_parameter("table_backoff_m", table_backoff_m_, 0.0015, "Rise after a finger touches the table").range(0.0, 0.05).units("m");
    declare_parameter("contact_force_n", limits_.contact_force_n, 1.0,
                      "A finger pressing this hard during the descent touches something: off the table, the descent stops")
        .range(0.01, 1000.0).units("N");
    declare_parameter("max_descent_force_n", limits_.max_force_n, 20.0,
                      "No finger may press harder during the descent, on the table or not: the descent stops and backs off")
        .range(0.1, 1000.0).units("N");
    declare_parameter("max_descent_retries", max_retries_, 5,
                      "Descents again after a finger landed on the object; then the close gives up (missed)")
        .range(0, 20);
    declare_parameter("retry_rise_m", retry_rise_m_, 0.01, "Rise above where a finger landed before trying again")
        .range(0.001, 0.2).units("m");
    declare_parameter("retry_widen_m", realign_.widen_m, 0.003, "More opening per retry, each side (a single landed finger's side: twice)")
        .range(0.0, 0.05).units("m");
    declare_parameter("retry_sideways_m", realign_.sideways_m, 0.010,
                      "Shift along Y_e (the fingers' 20 mm width) from the second retry on: +1, -1, +2, -2 ... times this")
        .range(0.0, 0.05).units("m");
    declare_parameter("open_wait_s", open_wait_s_, 0.6, "Longest wait for the fingers to open").range(0.0, 10.0).units("s");
    declare_parameter("close_timeout_s", close_timeout_s_, 2.5, "Longest wait for both fingers to press the object")
        .range(0.1, 60.0).units("s");
    declare_parameter("min_width_m", min_width_m_, 0.002, "Fingers closed below this width hold nothing").range(0.0, 0.1).units("m");
    slow_.linear_gain = 3.0;
    // Backing off and realigning cover a centimetre or so: a stiffer approach of the goal, so that
    // a retry costs about 2.5 s, not 4 (the tolerance is 1 mm).
    retry_.linear_gain = 6.0;
  }

  Status configure() override {
    if (limits_.contact_force_n >= limits_.max_force_n)
      return Status::refuse("parameter 'contact_force_n' (" + fixed(limits_.contact_force_n, 2) + " N) must be below 'max_descent_force_n' (" +
                            fixed(limits_.max_force_n, 2) + " N): a touch must be felt before the force bound");
    if (2.0 * plan_params_.opening_margin_m >= plan_params_.max_opening_m)
      return Status::refuse("parameter 'opening_margin_m' (" + fixed(plan_params_.opening_margin_m * 1e3, 1) +
                            " mm each side) leaves no grasp within 'max_opening_m' (" + fixed(plan_params_.max_opening_m * 1e3, 1) + " mm)");
    realign_.max_opening_m = plan_params_.max_opening_m;
    retry_.max_linear_m_s = fast_.max_linear_m_s;
    const control::CalibrationChoice choice = control::choose_calibration(calibration_file_, true);
    if (!choice.calibration) return Status::refuse("parameter 'calibration': " + choice.error);
    const vision::RigidTransform e_T_l = choice.calibration->left_configuration->end_effector_from_camera();
    e_T_left_ = Eigen::Isometry3d::Identity();
    e_T_left_.linear() = e_T_l.rotation();
    e_T_left_.translation() = e_T_l.apply(Eigen::Vector3d::Zero());
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const auto pose = read_tcp_pose(tcp_pose_, status_);
    if (!pose) return;
    if (visit_.begin(ctx.cycle())) begin_visit(ctx, *pose);
    const double t = ctx.time_s() - phase_start_s_;
    const double width = width_in_.get() ? *width_in_.get() : std::nan("");
    FingerReading reading;
    reading.left_force_n = left_force_.get() ? *left_force_.get() : 0.0;
    reading.right_force_n = right_force_.get() ? *right_force_.get() : 0.0;
    reading.table_contact = table_contact_.get() && *table_contact_.get();
    Screw command = Screw::Zero();
    switch (phase_) {
      case Phase::open:
        gripper_.write() = "width";
        gripper_width_.write() = plan_.opening_m;
        if (std::abs(width - plan_.opening_m) < 0.002 || t >= open_wait_s_) enter(ctx, Phase::above);
        break;
      case Phase::above:
        command = screw_towards(*pose, plan_.above, fast_);
        if (reached(*pose, plan_.above, 0.002, 0.02)) enter(ctx, Phase::descend);
        break;
      case Phase::descend: {
        const DescentCheck felt = check_descent(reading, limits_);
        if (felt.verdict == Descent::table && !touched_table_) {
          // The table is higher than the plan thought: close from just above it.
          touched_table_ = true;
          target_.translation().z() = pose->translation().z() + table_backoff_m_;
        } else if (felt.verdict == Descent::landed) {
          if (felt.force_n <= limits_.max_force_n && pose->translation().z() - target_.translation().z() < kDown_m) {
            enter(ctx, Phase::close);  // down already: a finger against the object's side
          } else {
            landed(ctx, *pose, felt, reading.table_contact);  // no motion this cycle: the arm stops pressing at once
          }
          break;
        }
        command = screw_towards(*pose, target_, slow_);
        if (reached(*pose, target_, 0.0008, 0.02)) enter(ctx, Phase::close);
        break;
      }
      case Phase::back_off:
        // The stop takes effect a cycle after the touch was read: its force counts too.
        peak_force_n_ = std::max({peak_force_n_, reading.left_force_n, reading.right_force_n});
        command = screw_towards(*pose, retreat_to_, retry_);
        if (reached(*pose, retreat_to_, 0.001, 0.02)) {
          if (tries_ > max_retries_) {
            fail(ctx, landing_sentence() + ": a finger landed on every one of " + std::to_string(tries_) +
                          " tries (max_descent_retries = " + std::to_string(max_retries_) + "), the largest force " +
                          fixed(peak_force_n_, 0) + " N");
            break;
          }
          try_ = realign(try_, landing_fingers_, tries_, realign_);
          target_ = shifted(plan_.at_grasp, try_.offset_e_m);
          retreat_to_ = target_;
          retreat_to_.translation().z() = std::max(landing_z_m_ + retry_rise_m_, pose->translation().z());
          touched_table_ = false;
          enter(ctx, Phase::realign);
        }
        break;
      case Phase::realign:
        gripper_.write() = "width";
        gripper_width_.write() = try_.opening_m;
        command = screw_towards(*pose, retreat_to_, retry_);
        if (reached(*pose, retreat_to_, 0.001, 0.02) && (std::abs(width - try_.opening_m) < 0.002 || t >= open_wait_s_))
          enter(ctx, Phase::descend);
        break;
      case Phase::close: {
        command = screw_towards(*pose, target_, slow_);
        gripper_.write() = "close";
        const bool holding = holding_.get() && *holding_.get();
        stable_ = std::abs(width - last_width_) < 2e-4 ? stable_ + 1 : 0;
        if (holding && stable_ >= 3) {
          ctx.raise("grasped", "both fingers press the object, " + millimetres(width) + " apart" +
                                   (tries_ > 0 ? " (after " + std::to_string(tries_) + " retries: " + landing_sentence() + ")" : ""));
          enter(ctx, Phase::done);
        } else if (width < min_width_m_ || t >= close_timeout_s_) {
          fail(ctx, width < min_width_m_ ? "the fingers closed on nothing"
                                         : "the fingers did not press the object from both sides within the timeout");
        }
        break;
      }
      case Phase::done:
        command = screw_towards(*pose, target_, slow_);
        break;
      case Phase::failed:
        break;
    }
    last_width_ = width;
    velocity_.write() = to_vector(command);
    std::string what = phase_ == Phase::failed ? why_ : detail_;
    if (tries_ > 0 && phase_ != Phase::failed)
      what += "; try " + std::to_string(std::min(tries_, max_retries_) + 1) + " of " + std::to_string(max_retries_ + 1) + " after " +
              landing_sentence();
    status_.write() = phase_name() + ": " + what;
  }

 private:
  void begin_visit(const StepContext& ctx, const Eigen::Isometry3d& pose) {
    touched_table_ = false;
    stable_ = 0;
    last_width_ = std::nan("");
    tries_ = 0;
    peak_force_n_ = 0.0;
    const std::vector<double>* p = points_.get();
    const std::vector<double>* seen_from = view_pose_.get();
    const auto view = seen_from ? pose_from_vector(*seen_from) : std::nullopt;
    if (!p || p->size() != 6 || !view) {
      fail(ctx, "no visual estimate of the grasp points at the end of the approach (points or view_pose absent)");
      return;
    }
    const Eigen::Isometry3d world_T_left = *view * e_T_left_;
    const Eigen::Vector3d p1 = world_T_left * Eigen::Vector3d((*p)[0], (*p)[1], (*p)[2]);
    const Eigen::Vector3d p2 = world_T_left * Eigen::Vector3d((*p)[3], (*p)[4], (*p)[5]);
    plan_ = plan_grasp(p1, p2, tool_yaw(pose), plan_params_);
    if (!plan_.ok()) {
      fail(ctx, plan_.error);
      return;
    }
    target_ = plan_.at_grasp;
    try_ = DescentTry{};
    try_.opening_m = plan_.opening_m;
    detail_ = "grasp " + millimetres(plan_.grasp_width_m) + " wide at (" + std::to_string(plan_.at_grasp.translation().x()) +
              ", " + std::to_string(plan_.at_grasp.translation().y()) + ") m, top " + millimetres(plan_.top_z_m) +
              " above the world origin, opening " + millimetres(plan_.opening_m);
    enter(ctx, Phase::open);
  }

  // A finger landed on the object (or pressed too hard): remember where, back off straight up.
  void landed(const StepContext& ctx, const Eigen::Isometry3d& pose, const DescentCheck& felt, bool table_contact) {
    ++tries_;
    landing_fingers_ = felt.fingers;
    landing_force_n_ = felt.force_n;
    landing_z_m_ = pose.translation().z();
    peak_force_n_ = std::max(peak_force_n_, felt.force_n);
    landing_on_ = touched_.get() && !touched_.get()->empty() ? "'" + *touched_.get() + "'" : std::string("the object");
    landing_table_ = table_contact;  // landed although on the table: it pressed too hard
    retreat_to_ = pose;
    retreat_to_.translation().z() += retry_rise_m_;
    enter(ctx, Phase::back_off);
  }

  // "the right finger landed on 'l_shape' at 9.4 mm above the table, 280 N"
  std::string landing_sentence() const {
    const std::string height = fixed((landing_z_m_ - plan_params_.table_z_m) * 1e3, 1) + " mm above the table, " + fixed(landing_force_n_, 0) + " N";
    if (landing_table_) return finger_names(landing_fingers_) + " pressed harder than max_descent_force_n at " + height;
    return finger_names(landing_fingers_) + " landed on " + landing_on_ + " at " + height;
  }

  void enter(const StepContext& ctx, Phase phase) {
    phase_ = phase;
    phase_start_s_ = ctx.time_s();
  }

  void fail(const StepContext& ctx, std::string why) {
    why_ = std::move(why);
    ctx.raise("missed", why_);
    enter(ctx, Phase::failed);
  }

  std::string phase_name() const {
    switch (phase_) {
      case Phase::open: return "open";
      case Phase::above: return "above";
      case Phase::descend: return "descend";
      case Phase::back_off: return "back_off";
      case Phase::realign: return "realign";
      case Phase::close: return "close";
      case Phase::done: return "grasped";
      case Phase::failed: return "missed";
    }
    return "?";
  }

  Input<std::vector<double>>& points_ = declare_input<std::vector<double>>(
      "points", "The 3D grasp points [X1 Y1 Z1 X2 Y2 Z2] in the left camera frame, m (delay=\"1\")", Presence::optional);
  Input<std::vector<double>>& view_pose_ = declare_input<std::vector<double>>(
      "view_pose", "The tool pose the points were seen from [x y z qx qy qz qw] (tcp_pose, delay=\"1\")", Presence::optional);
  Input<std::vector<double>>& tcp_pose_ =
      declare_input<std::vector<double>>("tcp_pose", "The tool pose [x y z qx qy qz qw] in the world now");
  Input<bool>& holding_ = declare_input<bool>("holding", "Both fingers press the object (sim.finger_contacts)", Presence::optional);
  Input<bool>& table_contact_ = declare_input<bool>("table_contact", "A finger touches the table", Presence::optional);
  Input<double>& width_in_ = declare_input<double>("width_m", "The gripper's opening now (sim.gripper's width_m)", Presence::optional);
  Input<double>& left_force_ =
      declare_input<double>("left_force_n", "Normal force on the left (+X_e) finger (sim.finger_contacts); absent: 0", Presence::optional);
  Input<double>& right_force_ =
      declare_input<double>("right_force_n", "Normal force on the right (-X_e) finger (sim.finger_contacts); absent: 0", Presence::optional);
  Input<std::string>& touched_ =
      declare_input<std::string>("touched", "Name of the object a finger touches, for the messages", Presence::optional);
  Output<std::vector<double>>& velocity_ =
      declare_output<std::vector<double>>("velocity", "The tcp screw [vx vy vz wx wy wz] in the end-effector frame");
  Output<std::string>& gripper_ = declare_output<std::string>("gripper", "Gripper command: width while opening, close to grasp");
  Output<double>& gripper_width_ = declare_output<double>("gripper_width_m", "The opening for the 'width' command");
  Output<std::string>& status_ = declare_output<std::string>("status", "open, above, descend, back_off, realign, close, grasped or missed, then ': ' and a sentence");

  std::string calibration_file_;
  GraspPlanParams plan_params_;
  MotionGains fast_, slow_, retry_;
  double table_backoff_m_, open_wait_s_, close_timeout_s_, min_width_m_;
  DescentLimits limits_;
  RealignParams realign_;
  int max_retries_ = 5;
  double retry_rise_m_ = 0.01;
  Eigen::Isometry3d e_T_left_ = Eigen::Isometry3d::Identity();
  VisitTracker visit_;
  GraspPlan plan_;
  Phase phase_ = Phase::failed;
  double phase_start_s_ = 0.0;
  bool touched_table_ = false;
  Eigen::Isometry3d target_ = Eigen::Isometry3d::Identity();      // where this try closes
  Eigen::Isometry3d retreat_to_ = Eigen::Isometry3d::Identity();  // backing off, then realigning
  DescentTry try_;
  int tries_ = 0;  // landings so far in this visit
  int landing_fingers_ = 0;
  double landing_force_n_ = 0.0, landing_z_m_ = 0.0, peak_force_n_ = 0.0;
  std::string landing_on_;
  bool landing_table_ = false;
  int stable_ = 0;
  double last_width_ = 0.0;
  std::string detail_, why_;
};

}  // namespace
}  // namespace agarre::mission

AGARRE_COMPONENT(agarre::mission::FinalClose, "mission.final_close",
                 "Completes the grasp from the approach's target position with the last visual estimate and the finger contacts.")
