// sequencing.grasp_mission: the grasp-mission machine (mission/, Boost.MSM) as a sequencer
// (thesis §7.3). The task XML binds its states to behaviors and its events to signals.
//
//   pre_position --positioned--> grasp_approach --converged--> final_close --grasped--> lift_verify --verified--> succeeded
//   grasp_approach --lost--> re_acquire --backed_off--> pre_position              (max_reacquire)
//   grasp_approach --infeasible--> re_position --repositioned--> pre_position     (max_reposition)
//   final_close, lift_verify --contact_lost / slipped--> reopen --opened--> retreat --retreated--> grasp_approach (max_retries)
//   a recovery beyond its limit, or timeout / fault in any state --> safe_stop --stopped / timeout / fault--> failed
#include <array>

#include "agarre/host/sequencer.hpp"
#include "agarre/sequencing/grasp_mission_machine.hpp"

namespace agarre::sequencing {
namespace {

struct StateDoc {
  MissionState state;
  const char* doc;
  Outcome outcome;
};
constexpr std::array<StateDoc, kMissionStateCount> kStates{{
    {MissionState::pre_position, "Bring the object into view of both cameras at approach height, roughly centred; search when none is seen", Outcome::running},
    {MissionState::grasp_approach, "Visual approach to the target grasp position (thesis figure 3.6)", Outcome::running},
    {MissionState::final_close, "Complete the approach from the target position and close until both fingers touch", Outcome::running},
    {MissionState::lift_verify, "Lift, hold, check with contacts and vision that the object is still between the fingers", Outcome::running},
    {MissionState::re_acquire, "The object was lost: back off and look again", Outcome::running},
    {MissionState::re_position, "The target was infeasible: move to another viewpoint", Outcome::running},
    {MissionState::reopen, "Contact lost or slipped: open the gripper", Outcome::running},
    {MissionState::retreat, "Back off from the object before approaching again", Outcome::running},
    {MissionState::safe_stop, "Zero velocity; the gripper opens, or keeps holding an object it holds", Outcome::running},
    {MissionState::succeeded, "The object is lifted and held", Outcome::succeeded},
    {MissionState::failed, "The mission gave up (see the reason)", Outcome::failed},
}};

struct EventDoc {
  MissionEvent event;
  const char* doc;
};
constexpr std::array<EventDoc, kMissionEventCount> kEvents{{
    {MissionEvent::positioned, "pre_position reached: the object is in view of both cameras"},
    {MissionEvent::converged, "the approach reached its target grasp position"},
    {MissionEvent::grasped, "both fingers touch the object with the force limit"},
    {MissionEvent::verified, "lifted and held: the object is still between the fingers"},
    {MissionEvent::lost, "the object left the view during the approach"},
    {MissionEvent::backed_off, "re_acquire is done"},
    {MissionEvent::infeasible, "the target grasp cannot be reached from here"},
    {MissionEvent::repositioned, "re_position is done"},
    {MissionEvent::contact_lost, "a finger lost contact while closing or lifting"},
    {MissionEvent::slipped, "the object slipped while lifting"},
    {MissionEvent::opened, "the gripper is open again"},
    {MissionEvent::retreated, "retreat is done"},
    {MissionEvent::timeout, "the state ran longer than its timeout_s (raised by the host)"},
    {MissionEvent::fault, "a component failed (bind it to '*:failed')"},
    {MissionEvent::stopped, "the safe stop is complete"},
}};

class GraspMission final : public Sequencer {
 public:
  GraspMission() {
    declare_parameter("max_retries", limits_.max_retries, 2,
                      "Reopen-retreat-approach cycles after contact_lost or slipped before giving up")
        .range(0, 100);
    declare_parameter("max_reacquire", limits_.max_reacquire, 3, "re_acquire visits after lost before giving up").range(0, 100);
    declare_parameter("max_reposition", limits_.max_reposition, 3, "re_position visits after infeasible before giving up")
        .range(0, 100);
    declare_parameter("safe_stop_timeout_s", safe_stop_timeout_s_, 5.0,
                      "Default timeout of safe_stop, so that a mission ends without a 'stopped' signal (0: none)")
        .range(0.0, 3600.0)
        .units("s");
    for (const auto& s : kStates) declare_state(name(s.state), s.doc, s.outcome);
    for (const auto& e : kEvents) declare_event(name(e.event), e.doc);
    set_initial_state(name(MissionState::pre_position));
  }

  Status configure() override {
    find_state_mutable(name(MissionState::safe_stop))->timeout_s = safe_stop_timeout_s_;
    return Status::success();
  }
  Status start() override {
    machine_ = std::make_unique<GraspMissionMachine>(limits_);
    machine_->start();
    return Status::success();
  }
  void stop() override { machine_.reset(); }

  SequencerStep process(std::string_view event) override {
    SequencerStep step;
    if (!machine_) return step;
    step.from = current_state();
    for (const auto& e : kEvents)
      if (event == name(e.event)) step.handled = machine_->process(e.event);
    step.to = current_state();
    return step;
  }
  std::string current_state() const override {
    return machine_ ? name(machine_->state()) : initial_state();
  }
  std::string reason() const override { return machine_ ? machine_->reason() : std::string(); }
  std::string failure_state() const override {
    const auto state = machine_ ? machine_->failure_state() : std::nullopt;
    return state ? std::string(name(*state)) : std::string();
  }

 private:
  MissionLimits limits_;
  double safe_stop_timeout_s_ = 5.0;
  std::unique_ptr<GraspMissionMachine> machine_;
};

}  // namespace
}  // namespace agarre::sequencing

AGARRE_SEQUENCER(agarre::sequencing::GraspMission, "sequencing.grasp_mission",
                 "The grasp mission: pre-position, approach, final close, lift and verify, with recoveries and a safe stop.")
