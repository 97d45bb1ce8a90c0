// mission.safety_guard: the safety behavior that runs concurrently with all the others (issue 8,
// thesis §7.3): the last filter before the arm. It bounds the speed and the acceleration of the
// command (control::limit_twist), removes the part of it that would take the tcp out of the
// workspace box, push a finger into the table or push down while a finger presses harder than
// max_finger_force_n (mission::guard_workspace; issue 24: a finger on the object was pressed at up
// to 390 N), and stops the arm when the object leaves the view during the approach (the control
// law's `features_lost`).
//
//   command         --->+----------------------+--> velocity  the command sent to the arm (zero without one)
//   tcp_pose        --->| mission.safety_guard |--> stop      bool, true while the guard holds the arm
//   table_contact   --->|                      |--> status
//   approach_status --->|                      |
//   left_force_n    --->|                      |
//   right_force_n   --->+----------------------+
// Signals: left_view (the object left an image during the approach; once per loss),
// outside_workspace (the tcp left the box; once per excursion).
#include <algorithm>

#include "agarre/control/velocity_limits.hpp"
#include "agarre/mission/workspace_guard.hpp"
#include "mission_component.hpp"

namespace agarre::mission {
namespace {

class SafetyGuard final : public Component {
 public:
  SafetyGuard() {
    declare_safety_component("it limits the arm's speed, acceleration, workspace and finger forces; a live change could loosen "
                             "the limits while the arm moves");
    declare_parameter("workspace_min_m", min_, std::vector<double>{0.25, -0.30, 0.002}, "Lower corner of the tcp's box [x y z] (world)")
        .range(-100.0, 100.0).units("m");
    declare_parameter("workspace_max_m", max_, std::vector<double>{0.75, 0.30, 0.45}, "Upper corner of the tcp's box [x y z] (world)")
        .range(-100.0, 100.0).units("m");
    declare_parameter("outside_tolerance_m", box_.outside_tolerance_m, 0.001,
                      "The tcp beyond the box by more than this raises outside_workspace (the arm lags its clipped "
                      "command by a fraction of a millimetre)")
        .range(0.0, 1.0).units("m");
    declare_parameter("max_finger_force_n", box_.max_finger_force_n, 30.0,
                      "While a finger presses harder than this, the arm does not move down (the final close stops its "
                      "descent at 20 N, the grip is 6 N); 0: no bound")
        .range(0.0, 1000.0).units("N");
    declare_parameter("max_linear_m_s", limits_.max_linear_speed_m_s, 0.12, "Speed limit; 0: none").range(0.0, 10.0).units("m/s");
    declare_parameter("max_angular_rad_s", limits_.max_angular_speed_rad_s, 1.0, "Turn rate limit; 0: none").range(0.0, 50.0).units("rad/s");
    declare_parameter("max_linear_m_s2", limits_.max_linear_acceleration_m_s2, 0.6, "Acceleration limit; 0: none")
        .range(0.0, 1000.0).units("m/s^2");
    declare_parameter("max_angular_rad_s2", limits_.max_angular_acceleration_rad_s2, 6.0, "Angular acceleration limit; 0: none")
        .range(0.0, 1000.0).units("rad/s^2");
  }

  Status configure() override {
    if (min_.size() != 3 || max_.size() != 3) return Status::refuse("workspace_min_m and workspace_max_m need 3 values [x y z]");
    for (int i = 0; i < 3; ++i) {
      box_.min_m[i] = min_[i];
      box_.max_m[i] = max_[i];
      if (!(min_[i] < max_[i])) return Status::refuse("workspace_min_m must be below workspace_max_m on every axis");
    }
    previous_ = Screw::Zero();
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    Screw desired = Screw::Zero();
    std::string why;
    if (const std::vector<double>* c = command_.get()) {
      if (c->size() == 6) desired = Eigen::Map<const Screw>(c->data());
      else if (c->size() == 4) desired << (*c)[0], (*c)[1], (*c)[2], 0.0, 0.0, (*c)[3];
      else why = "a command of " + std::to_string(c->size()) + " values (4 or 6 expected)";
      if (!desired.allFinite()) {
        desired = Screw::Zero();
        why = "a non-finite command";
      }
    }
    bool stop = !why.empty();
    // The object left the view while the law servoed: hold still until the sequencer recovers.
    const std::string* approach = approach_status_.get();
    const bool lost = approach && approach->rfind("features_lost", 0) == 0;
    if (lost) {
      if (!lost_) ctx.raise("left_view", approach->substr(0, approach->find(';')));
      stop = true;
      why = "the object left the view during the approach";
    }
    lost_ = lost;
    if (stop) desired = Screw::Zero();
    const double period = ctx.period_s() > 0.0 ? ctx.period_s() : 0.04;
    Screw command = control::limit_twist(desired, previous_, limits_, period).twist;
    if (const std::vector<double>* p = tcp_pose_.get()) {
      if (const auto pose = pose_from_vector(*p)) {
        const double force = std::max(left_force_.get() ? *left_force_.get() : 0.0, right_force_.get() ? *right_force_.get() : 0.0);
        const GuardResult g = guard_workspace(command, *pose, box_, table_contact_.get() && *table_contact_.get(), period, force);
        command = g.command;
        if (g.outside && !outside_) ctx.raise("outside_workspace", g.reason);
        outside_ = g.outside;
        if (g.clipped) why += (why.empty() ? "" : "; ") + g.reason;
      }
    }
    previous_ = command;
    velocity_.write() = to_vector(command);
    stop_.write() = stop;
    status_.write() = why.empty() ? "ok" : (stop ? "stopped: " : "clipped: ") + why;
  }

 private:
  Input<std::vector<double>>& command_ =
      declare_input<std::vector<double>>("command", "The behaviors' combined screw (the arbiter's out); absent: zero", Presence::optional);
  Input<std::vector<double>>& tcp_pose_ =
      declare_input<std::vector<double>>("tcp_pose", "The tool pose [x y z qx qy qz qw] in the world", Presence::optional);
  Input<bool>& table_contact_ = declare_input<bool>("table_contact", "A finger touches the table", Presence::optional);
  Input<double>& left_force_ = declare_input<double>("left_force_n", "Normal force on the left finger [N]", Presence::optional);
  Input<double>& right_force_ = declare_input<double>("right_force_n", "Normal force on the right finger [N]", Presence::optional);
  Input<std::string>& approach_status_ =
      declare_input<std::string>("approach_status", "The control law's status (control.visual_servo's status)", Presence::optional);
  Output<std::vector<double>>& velocity_ =
      declare_output<std::vector<double>>("velocity", "The screw for the arm [vx vy vz wx wy wz] in the end-effector frame");
  Output<bool>& stop_ = declare_output<bool>("stop", "Whether the guard holds the arm still this cycle");
  Output<std::string>& status_ = declare_output<std::string>("status", "ok, clipped or stopped, then ': ' and why");

  std::vector<double> min_, max_;
  control::VelocityLimits limits_;
  Workspace box_;
  Screw previous_ = Screw::Zero();
  bool lost_ = false, outside_ = false;
};

}  // namespace
}  // namespace agarre::mission

AGARRE_COMPONENT(agarre::mission::SafetyGuard, "mission.safety_guard",
                 "Speed, acceleration, workspace, table and finger force guard of the arm's command; stops when the object leaves the view.")
