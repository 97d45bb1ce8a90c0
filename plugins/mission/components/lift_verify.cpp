// mission.lift_verify: the control task after the grasp (thesis §6.3.1, left out there; issue 8):
// lift the object by lift_m, hold it still for hold_s, and check with the finger contacts that it
// stays between the fingers the whole time. The hold ends only with the tool still at the goal:
// a late or wrong pose makes the lift overshoot and swing (fault campaign, docs/reliability.md),
// and a mission must not end "succeeded" with the arm still moving.
//
//   tcp_pose --->+----------------------+--> velocity  [vx vy vz wx wy wz] (e frame)
//   holding  --->| mission.lift_verify  |--> status
//   touched  --->+----------------------+
// Signals: verified (held through the lift and the hold), slipped (the contacts lost the object
// for more than max_lost_cycles cycles in a row).
#include "agarre/mission/stillness.hpp"
#include "mission_component.hpp"

namespace agarre::mission {
namespace {

class LiftVerify final : public Component {
 public:
  LiftVerify() {
    declare_parameter("lift_m", lift_m_, 0.10, "How far to lift, along world +Z").range(0.0, 1.0).units("m");
    declare_parameter("max_linear_m_s", gains_.max_linear_m_s, 0.05, "Speed limit of the lift").range(0.001, 1.0).units("m/s");
    declare_parameter("hold_s", hold_s_, 2.0, "How long to hold the object still after the lift").range(0.0, 600.0).units("s");
    declare_parameter("max_lost_cycles", max_lost_cycles_, 2, "Cycles in a row without holding that count as a slip").range(0, 1000);
    declare_parameter("max_silent_cycles", max_silent_cycles_, 5,
                      "Cycles in a row with no contact reading at all (absent, not false) after which the step fails: a silent "
                      "sensor is a fault, not a slip")
        .range(0, 1000);
    declare_parameter("still_m_s", still_m_s_, 0.002,
                      "The tool counts as still below this speed (from its pose between two cycles)")
        .range(0.0001, 1.0)
        .units("m/s");
    declare_parameter("still_s", still_s_, 0.5, "How long the tool must have been still at the goal before the hold is verified")
        .range(0.0, 60.0)
        .units("s");
  }

  void step(const StepContext& ctx) override {
    const auto pose = read_tcp_pose(tcp_pose_, status_);
    if (!pose) return;
    if (visit_.begin(ctx.cycle())) {
      goal_ = *pose;
      goal_.translation().z() += lift_m_;
      lifted_at_s_.reset();
      lost_ = 0;
      silent_ = 0;
      seen_reading_ = false;
      finished_ = false;
      stillness_ = StillnessClock(still_m_s_);
    }
    // The gripper's own status is a second opinion: one lying sensor neither fakes a slip (which
    // would reopen the fingers and drop the object) nor hides one the other sees.
    const bool gripper_holds = gripper_says_holding(gripper_status_);
    const bool holding = (holding_.get() && *holding_.get()) || gripper_holds;
    const std::string what = touched_.get() && !touched_.get()->empty() ? "'" + *touched_.get() + "'" : "the object";
    velocity_.write() = to_vector(screw_towards(*pose, goal_, gains_));
    if (finished_) {
      status_.write() = "verified: " + what + " held";
      return;
    }
    // No reading at all is the sensor's failure, not a slip: a slip would reopen the fingers
    // and drop the object; a failure stops the mission, and the stop keeps holding.
    if (holding_.get()) seen_reading_ = true;
    silent_ = holding_.get() ? 0 : silent_ + 1;
    if (seen_reading_ && silent_ > max_silent_cycles_)
      throw std::runtime_error("the finger contacts have given no reading for " + std::to_string(silent_) +
                               " cycles (max_silent_cycles " + std::to_string(max_silent_cycles_) + "): the sensor is silent");
    if (!holding_.get() && seen_reading_ && !gripper_holds) return;  // wait for a reading: no slip counted
    lost_ = holding ? 0 : lost_ + 1;
    if (lost_ > max_lost_cycles_) {
      ctx.raise("slipped", what + " left the fingers " + (lifted_at_s_ ? "while held up" : "during the lift"));
      finished_ = true;
      status_.write() = "slipped: the contacts lost " + what;
      return;
    }
    const bool at_goal = reached(*pose, goal_, 0.002, 0.02);
    if (!lifted_at_s_ && at_goal) lifted_at_s_ = ctx.time_s();
    const bool settled = stillness_.update(pose->translation(), at_goal, ctx.time_s(), ctx.period_s()) >= still_s_;
    if (lifted_at_s_ && ctx.time_s() - *lifted_at_s_ >= hold_s_ && settled) {
      ctx.raise("verified", what + " lifted " + millimetres(lift_m_) + " and held for " + std::to_string(hold_s_) + " s");
      finished_ = true;
    }
    const bool held_long_enough = lifted_at_s_ && ctx.time_s() - *lifted_at_s_ >= hold_s_;
    status_.write() = std::string(lifted_at_s_ ? "holding: " : "lifting: ") + what + (holding ? " between the fingers" : " not felt") +
                      (held_long_enough ? ", waiting for the arm to be still" : "");
  }

 private:
  Input<std::vector<double>>& tcp_pose_ =
      declare_input<std::vector<double>>("tcp_pose", "The tool pose [x y z qx qy qz qw] in the world");
  Input<bool>& holding_ = declare_input<bool>("holding", "Both fingers press the object (sim.finger_contacts)", Presence::optional);
  Input<std::string>& gripper_status_ = declare_input<std::string>(
      "gripper_status", "The gripper's status (sim.gripper): '...: holding' counts as held too", Presence::optional);
  Input<std::string>& touched_ = declare_input<std::string>("touched", "Name of the object held, for the messages", Presence::optional);
  Output<std::vector<double>>& velocity_ =
      declare_output<std::vector<double>>("velocity", "The tcp screw [vx vy vz wx wy wz] in the end-effector frame");
  Output<std::string>& status_ = declare_output<std::string>("status", "lifting, holding, verified or slipped, then ': ' and a sentence");

  double lift_m_, hold_s_;
  double still_m_s_ = 0.002, still_s_ = 0.5;
  StillnessClock stillness_{still_m_s_};
  int max_lost_cycles_;
  int max_silent_cycles_ = 5;
  int silent_ = 0;
  bool seen_reading_ = false;  // the sensor has spoken in this visit: its silence is then a failure
  MotionGains gains_;
  VisitTracker visit_;
  Eigen::Isometry3d goal_ = Eigen::Isometry3d::Identity();
  std::optional<double> lifted_at_s_;
  int lost_ = 0;
  bool finished_ = false;
};

}  // namespace
}  // namespace agarre::mission

AGARRE_COMPONENT(agarre::mission::LiftVerify, "mission.lift_verify",
                 "Lifts the grasped object, holds it and checks with the finger contacts that it stays between the fingers.")
