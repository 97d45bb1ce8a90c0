// mission.retreat: the recovery motions of the mission (issue 8): back off and look again
// (re_acquire, re_position), reopen, retreat before a retry, and the safe stop (zero velocity; the
// gripper opens, or keeps an object it holds). On each visit: the gripper command, a rise of
// rise_m along world +Z (capped at max_height_m), then, once there and wait_s after the visit
// began, the signal `finished` (not `done`: that one ends the whole run). When both fingers press
// an object as the visit begins (`holding`), the visit commands gripper_when_holding instead: a
// safe stop during the lift must not drop the object in mid-air (issue 17).
//
//   tcp_pose --->+-----------------+--> velocity  [vx vy vz wx wy wz] (e frame; zero when rise_m = 0)
//   holding  --->| mission.retreat |--> gripper   the gripper command ('open' by default)
//                +-----------------+--> status
#include "mission_component.hpp"

namespace agarre::mission {
namespace {

class Retreat final : public Component {
 public:
  Retreat() {
    declare_parameter("rise_m", rise_m_, 0.06, "How far to rise along world +Z; 0: stay still").range(0.0, 1.0).units("m");
    declare_parameter("max_height_m", max_height_m_, 0.32, "The rise stops at this tcp height (world z)").range(0.0, 5.0).units("m");
    declare_parameter("max_linear_m_s", gains_.max_linear_m_s, 0.05, "Speed limit").range(0.001, 1.0).units("m/s");
    declare_parameter("gripper", gripper_command_, std::string("open"), "Gripper command while retreating; none: no command")
        .one_of({"open", "close", "hold", "none"});
    declare_parameter("wait_s", wait_s_, 0.5, "Shortest time in the state before 'finished' (the gripper moves)").range(0.0, 60.0).units("s");
    declare_parameter("gripper_when_holding", holding_command_, std::string("same"),
                      "Gripper command of a visit that begins with an object between the fingers (the holding input); "
                      "same: the gripper parameter")
        .one_of({"same", "open", "close", "hold", "none"});
  }

  void step(const StepContext& ctx) override {
    if (visit_.begin(ctx.cycle())) {
      // Two independent signals, so that a stop does not depend on the part that failed: the
      // finger contacts (holding) and the gripper's own status ("...: holding 'x'"). An object
      // is taken as held when either says so, or when the contacts say nothing at all (a
      // silent sensor must not make the stop open the fingers in mid-air).
      const bool contacts_hold = holding_.get() ? *holding_.get() : holding_.connected();
      const bool holding = contacts_hold || gripper_says_holding(gripper_status_);
      command_ = holding && holding_command_ != "same" ? holding_command_ : gripper_command_;
      held_at_start_ = holding;
      goal_set_ = false;
    }
    if (command_ != "none") gripper_.write() = command_;
    const std::vector<double>* pose_in = tcp_pose_.get();
    const auto pose = pose_in ? pose_from_vector(*pose_in) : std::nullopt;
    if (!pose) {
      velocity_.write() = to_vector(Screw::Zero());
      status_.write() = "no_pose: holding still";
      return;
    }
    if (!goal_set_) {
      goal_set_ = true;
      goal_ = *pose;
      goal_.translation().z() = std::max(pose->translation().z(), std::min(pose->translation().z() + rise_m_, max_height_m_));
      started_s_ = ctx.time_s();
      done_ = false;
    }
    // Without a rise there is nowhere to go: the arm still coasting from the last motion (a lift
    // cut short by a slip) must not keep the visit from finishing.
    const bool there = rise_m_ <= 0.0 || reached(*pose, goal_, 0.003, 0.05);
    velocity_.write() = to_vector(rise_m_ > 0.0 && !there ? screw_towards(*pose, goal_, gains_) : Screw::Zero());
    if (there && ctx.time_s() - started_s_ >= wait_s_ && !done_) {
      ctx.raise("finished", "tcp at " + millimetres(goal_.translation().z()) + ", gripper " + command_ +
                                (held_at_start_ ? " (an object was held)" : ""));
      done_ = true;
    }
    status_.write() = std::string(done_ ? "done" : there ? "waiting" : "rising") + ": to " + millimetres(goal_.translation().z());
  }

 private:
  Input<std::vector<double>>& tcp_pose_ =
      declare_input<std::vector<double>>("tcp_pose", "The tool pose [x y z qx qy qz qw] in the world", Presence::optional);
  Input<bool>& holding_ =
      declare_input<bool>("holding", "Both fingers press an object (sim.finger_contacts); connected but absent counts as holding",
                          Presence::optional);
  Input<std::string>& gripper_status_ = declare_input<std::string>(
      "gripper_status", "The gripper's status (sim.gripper): '...: holding' also counts as holding", Presence::optional);
  Output<std::vector<double>>& velocity_ =
      declare_output<std::vector<double>>("velocity", "The tcp screw [vx vy vz wx wy wz] in the end-effector frame");
  Output<std::string>& gripper_ = declare_output<std::string>("gripper", "The gripper command");
  Output<std::string>& status_ = declare_output<std::string>("status", "rising, waiting or done, then ': ' and the goal height");

  double rise_m_, max_height_m_, wait_s_;
  std::string gripper_command_, holding_command_;
  std::string command_ = "open";  // of this visit
  bool held_at_start_ = false;
  bool goal_set_ = false;
  MotionGains gains_;
  VisitTracker visit_;
  Eigen::Isometry3d goal_ = Eigen::Isometry3d::Identity();
  double started_s_ = 0.0;
  bool done_ = false;
};

}  // namespace
}  // namespace agarre::mission

AGARRE_COMPONENT(agarre::mission::Retreat, "mission.retreat",
                 "Recovery motion: a gripper command and a rise, then 'finished' (back off, reopen, retreat, safe stop).")
