// The grasp-mission state machine (thesis §7.3, and the control tasks before and after the
// grasp approach that §6.3.1 leaves out): pre-position, approach, final close, lift and verify,
// with recovery from a lost object, an infeasible target and a lost contact or slip, and a safe
// stop on timeout or fault. Written with Boost.MSM in a C++17 translation unit (Boost 1.74's
// MSM does not compile as C++20, docs/platform-notes.md); this header is plain C++ for both.
#pragma once

#include <memory>
#include <optional>
#include <string>

namespace agarre::sequencing {

enum class MissionState {
  pre_position,    // bring the object into view of both cameras at approach height
  grasp_approach,  // the visual approach of thesis figure 3.6, to the target grasp position
  final_close,     // complete the approach and close on contact
  lift_verify,     // lift, hold, check the object is still between the fingers
  re_acquire,      // object lost: back off and look again
  re_position,     // target infeasible: move elsewhere and start over
  reopen,          // contact lost or slipped: open the gripper
  retreat,         // then back off before approaching again
  safe_stop,       // zero velocity, gripper open
  succeeded,       // terminal
  failed,          // terminal
};
inline constexpr int kMissionStateCount = 11;

enum class MissionEvent {
  positioned,    // pre-position reached: object in view, roughly centred
  converged,     // the approach reached its target grasp position
  grasped,       // both fingers touch with the force limit
  verified,      // lifted and held, the object still between the fingers
  lost,          // the object left the view during the approach
  backed_off,    // re-acquire done
  infeasible,    // the target grasp cannot be reached
  repositioned,  // re-position done
  contact_lost,  // a finger lost contact while closing or lifting
  slipped,       // the object slipped while lifting
  opened,        // the gripper is open again
  retreated,     // retreat done
  timeout,       // the state ran longer than its timeout (raised by the host)
  fault,         // a component failed
  stopped,       // the safe stop is complete
};
inline constexpr int kMissionEventCount = 15;

const char* name(MissionState s);
const char* name(MissionEvent e);

// Guards: each recovery may be taken this many times in one mission; one more gives up.
struct MissionLimits {
  int max_retries = 2;     // reopen -> retreat -> approach, after contact_lost or slipped
  int max_reacquire = 3;   // re_acquire after lost
  int max_reposition = 3;  // re_position after infeasible
};

struct MissionCounters {
  int retries = 0;
  int reacquired = 0;
  int repositioned = 0;
};

class GraspMissionMachine {
 public:
  explicit GraspMissionMachine(MissionLimits limits);
  ~GraspMissionMachine();
  GraspMissionMachine(const GraspMissionMachine&) = delete;
  GraspMissionMachine& operator=(const GraspMissionMachine&) = delete;

  // Enters pre_position with the counters at zero.
  void start();
  // True when the event fired a transition of the current state; false when it ignores it.
  bool process(MissionEvent e);
  MissionState state() const;
  const MissionCounters& counters() const;
  // Why the mission is in safe_stop / failed / succeeded ("" before).
  const std::string& reason() const;
  // The state whose event led to the safe stop (timeout, fault, a recovery beyond its limit);
  // nullopt while none has.
  std::optional<MissionState> failure_state() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace agarre::sequencing
