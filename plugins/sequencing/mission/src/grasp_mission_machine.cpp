// The grasp mission as a Boost.MSM machine (functor front-end). A submachine, `Mission`, holds
// the normal and recovery states; the outer machine adds what holds in any of them: timeout or
// fault -> safe_stop -> failed. The submachine leaves through two exit points: done (to
// succeeded) and give_up (a recovery limit reached, to safe_stop). Nesting keeps both tables
// under MPL's 20 rows without writing "timeout from every state" nine times.
// Compiled as C++17 (docs/platform-notes.md, Boost 1.74); the header hides every Boost type.
// Transitions: the two tables below; the reasons a mission ends are built by the actions.
#include <optional>
#include "agarre/sequencing/grasp_mission_machine.hpp"

#include <boost/msm/back/state_machine.hpp>
#include <boost/msm/back/favor_compile_time.hpp>
#include <boost/msm/front/functor_row.hpp>
#include <boost/msm/front/state_machine_def.hpp>

#include <array>
#include <string>

namespace agarre::sequencing {

const char* name(MissionState s) {
  static constexpr std::array<const char*, kMissionStateCount> names{
      "pre_position", "grasp_approach", "final_close", "lift_verify", "re_acquire", "re_position",
      "reopen",       "retreat",        "safe_stop",   "succeeded",   "failed"};
  return names[static_cast<int>(s)];
}

const char* name(MissionEvent e) {
  static constexpr std::array<const char*, kMissionEventCount> names{
      "positioned", "converged", "grasped",   "verified", "lost",    "backed_off", "infeasible", "repositioned",
      "contact_lost", "slipped", "opened",    "retreated", "timeout", "fault",      "stopped"};
  return names[static_cast<int>(e)];
}

namespace {
namespace msm = boost::msm;
namespace mpl = boost::mpl;
using msm::front::none;
using msm::front::Row;

// What both levels share: the limits, the counters, the state to report and the reason.
struct Context {
  MissionLimits limits;
  MissionCounters counters;
  MissionState state = MissionState::pre_position;
  std::string reason;
  std::optional<MissionState> failure_state;  // where the event that led to the safe stop came
};

// ---- events: one type per MissionEvent ----
template <MissionEvent E>
struct Ev {
  static constexpr MissionEvent id = E;
};
using Positioned = Ev<MissionEvent::positioned>;
using Converged = Ev<MissionEvent::converged>;
using Grasped = Ev<MissionEvent::grasped>;
using Verified = Ev<MissionEvent::verified>;
using Lost = Ev<MissionEvent::lost>;
using BackedOff = Ev<MissionEvent::backed_off>;
using Infeasible = Ev<MissionEvent::infeasible>;
using Repositioned = Ev<MissionEvent::repositioned>;
using ContactLost = Ev<MissionEvent::contact_lost>;
using Slipped = Ev<MissionEvent::slipped>;
using Opened = Ev<MissionEvent::opened>;
using Retreated = Ev<MissionEvent::retreated>;
using Timeout = Ev<MissionEvent::timeout>;
using Fault = Ev<MissionEvent::fault>;
using Stopped = Ev<MissionEvent::stopped>;

// The events of the two exit points, made from whichever event led there.
struct MissionDone {
  MissionDone() = default;
  template <class E>
  MissionDone(const E&) {}  // NOLINT: MSM converts the triggering event implicitly
};
struct GaveUp {
  GaveUp() = default;
  template <class E>
  GaveUp(const E&) {}  // NOLINT
};

// A state that records its name in the context when entered.
template <MissionState S>
struct Named : msm::front::state<> {
  template <class Event, class Fsm>
  void on_entry(const Event&, Fsm& fsm) {
    fsm.ctx->state = S;
  }
};

// ---- guards and actions on the counters ----
// Which counter and limit a recovery uses.
enum class Recovery { retry, reacquire, reposition };
int& counter(Context& c, Recovery r) {
  return r == Recovery::retry ? c.counters.retries : r == Recovery::reacquire ? c.counters.reacquired : c.counters.repositioned;
}
int limit(const Context& c, Recovery r) {
  return r == Recovery::retry ? c.limits.max_retries : r == Recovery::reacquire ? c.limits.max_reacquire : c.limits.max_reposition;
}
const char* limit_name(Recovery r) {
  return r == Recovery::retry ? "max_retries" : r == Recovery::reacquire ? "max_reacquire" : "max_reposition";
}

template <Recovery R>
struct Allowed {
  template <class Evt, class Fsm, class S, class T>
  bool operator()(const Evt&, Fsm& fsm, S&, T&) const {
    return counter(*fsm.ctx, R) < limit(*fsm.ctx, R);
  }
};
template <Recovery R>
struct Exhausted {
  template <class Evt, class Fsm, class S, class T>
  bool operator()(const Evt& e, Fsm& fsm, S& s, T& t) const {
    return !Allowed<R>{}(e, fsm, s, t);
  }
};
template <Recovery R>
struct Count {
  template <class Evt, class Fsm, class S, class T>
  void operator()(const Evt&, Fsm& fsm, S&, T&) const {
    ++counter(*fsm.ctx, R);
  }
};
template <Recovery R>
struct GiveUpReason {
  template <class Evt, class Fsm, class S, class T>
  void operator()(const Evt&, Fsm& fsm, S&, T&) const {
    Context& c = *fsm.ctx;
    c.failure_state = c.state;
    c.reason = std::string("'") + name(Evt::id) + "' in " + name(c.state) + " after " + std::to_string(counter(c, R)) +
               " recover" + (counter(c, R) == 1 ? "y" : "ies") + " (" + limit_name(R) + " = " + std::to_string(limit(c, R)) + ")";
  }
};
// timeout or fault: which event, in which state of the mission.
struct StopReason {
  template <class Evt, class Fsm, class S, class T>
  void operator()(const Evt&, Fsm& fsm, S&, T&) const {
    fsm.ctx->failure_state = fsm.ctx->state;
    fsm.ctx->reason = std::string("'") + name(Evt::id) + "' in " + name(fsm.ctx->state);
  }
};
struct SuccessReason {
  template <class Evt, class Fsm, class S, class T>
  void operator()(const Evt&, Fsm& fsm, S&, T&) const {
    fsm.ctx->reason = "object lifted and verified";
  }
};

// The states of a mission, with recoveries.
struct Mission_ : msm::front::state_machine_def<Mission_> {
  struct PrePosition : Named<MissionState::pre_position> {};
  struct GraspApproach : Named<MissionState::grasp_approach> {};
  struct FinalClose : Named<MissionState::final_close> {};
  struct LiftVerify : Named<MissionState::lift_verify> {};
  struct ReAcquire : Named<MissionState::re_acquire> {};
  struct RePosition : Named<MissionState::re_position> {};
  struct Reopen : Named<MissionState::reopen> {};
  struct Retreat : Named<MissionState::retreat> {};
  struct Done : msm::front::exit_pseudo_state<MissionDone> {};
  struct GiveUp : msm::front::exit_pseudo_state<GaveUp> {};
  using initial_state = PrePosition;

  using R = Recovery;
  // clang-format off
  struct transition_table : mpl::vector<
    //   Source         Event         Target         Action                          Guard
    Row< PrePosition,   Positioned,   GraspApproach, none,                           none >,
    Row< GraspApproach, Converged,    FinalClose,    none,                           none >,
    Row< FinalClose,    Grasped,      LiftVerify,    none,                           none >,
    Row< LiftVerify,    Verified,     Done,          SuccessReason,                  none >,
    Row< GraspApproach, Lost,         ReAcquire,     Count<R::reacquire>,            Allowed<R::reacquire> >,
    Row< GraspApproach, Lost,         GiveUp,        GiveUpReason<R::reacquire>,     Exhausted<R::reacquire> >,
    Row< ReAcquire,     BackedOff,    PrePosition,   none,                           none >,
    Row< GraspApproach, Infeasible,   RePosition,    Count<R::reposition>,           Allowed<R::reposition> >,
    Row< GraspApproach, Infeasible,   GiveUp,        GiveUpReason<R::reposition>,    Exhausted<R::reposition> >,
    Row< RePosition,    Repositioned, PrePosition,   none,                           none >,
    Row< FinalClose,    ContactLost,  Reopen,        Count<R::retry>,                Allowed<R::retry> >,
    Row< FinalClose,    ContactLost,  GiveUp,        GiveUpReason<R::retry>,         Exhausted<R::retry> >,
    Row< LiftVerify,    ContactLost,  Reopen,        Count<R::retry>,                Allowed<R::retry> >,
    Row< LiftVerify,    ContactLost,  GiveUp,        GiveUpReason<R::retry>,         Exhausted<R::retry> >,
    Row< LiftVerify,    Slipped,      Reopen,        Count<R::retry>,                Allowed<R::retry> >,
    Row< LiftVerify,    Slipped,      GiveUp,        GiveUpReason<R::retry>,         Exhausted<R::retry> >,
    Row< Reopen,        Opened,       Retreat,       none,                           none >,
    Row< Retreat,       Retreated,    GraspApproach, none,                           none >
  > {};
  // clang-format on

  // An event a state does not handle is ignored (the default asserts).
  template <class Fsm, class Event>
  void no_transition(const Event&, Fsm&, int) {}
  template <class Fsm, class Event>
  void exception_caught(const Event&, Fsm&, std::exception&) {
    throw;  // actions only build strings: let bad_alloc reach the caller
  }

  Context* ctx = nullptr;
};
// favor_compile_time: a dispatch through boost::any instead of one table per event; a
// mission processes a few events per second, and the build takes a third less memory.
using Mission = msm::back::state_machine<Mission_, msm::back::favor_compile_time>;
}  // namespace
}  // namespace agarre::sequencing

// favor_compile_time needs the submachine's event processing generated where it is complete.
BOOST_MSM_BACK_GENERATE_PROCESS_EVENT(agarre::sequencing::Mission)

namespace agarre::sequencing {
namespace {

// What holds in every state of the mission.
struct Machine_ : msm::front::state_machine_def<Machine_> {
  struct SafeStop : Named<MissionState::safe_stop> {};
  struct Succeeded : Named<MissionState::succeeded> {};
  struct Failed : Named<MissionState::failed> {};
  using initial_state = Mission;

  // clang-format off
  struct transition_table : mpl::vector<
    //   Source                         Event        Target     Action      Guard
    Row< Mission,                       Timeout,     SafeStop,  StopReason, none >,
    Row< Mission,                       Fault,       SafeStop,  StopReason, none >,
    Row< Mission::exit_pt<Mission_::Done>,   MissionDone, Succeeded, none, none >,
    Row< Mission::exit_pt<Mission_::GiveUp>, GaveUp,      SafeStop,  none, none >,
    Row< SafeStop,                      Stopped,     Failed,    none,       none >,
    Row< SafeStop,                      Timeout,     Failed,    none,       none >
    // A fault in safe_stop does not end it: the failure that led here usually persists (a
    // component that throws every cycle), and ending the stop early would leave the arm moving
    // and the gripper in whatever state it was. The stop ends when it has stopped, or on its
    // timeout; the reason stays the first fault's.
  > {};
  // clang-format on

  template <class Fsm, class Event>
  void no_transition(const Event&, Fsm&, int) {}
  template <class Fsm, class Event>
  void exception_caught(const Event&, Fsm&, std::exception&) {
    throw;
  }

  Context* ctx = nullptr;
};
using Machine = msm::back::state_machine<Machine_, msm::back::favor_compile_time>;

}  // namespace

struct GraspMissionMachine::Impl {
  Context ctx;
  Machine fsm;
  template <class E>
  bool fire() {
    return fsm.process_event(E{}) == msm::back::HANDLED_TRUE;
  }
};

GraspMissionMachine::GraspMissionMachine(MissionLimits limits) : impl_(std::make_unique<Impl>()) {
  impl_->ctx.limits = limits;
  impl_->fsm.ctx = &impl_->ctx;
  impl_->fsm.get_state<Mission&>().ctx = &impl_->ctx;
}

GraspMissionMachine::~GraspMissionMachine() = default;

void GraspMissionMachine::start() {
  impl_->ctx.counters = {};
  impl_->ctx.reason.clear();
  impl_->ctx.failure_state.reset();
  impl_->fsm.start();
}

bool GraspMissionMachine::process(MissionEvent e) {
  switch (e) {
    case MissionEvent::positioned: return impl_->fire<Positioned>();
    case MissionEvent::converged: return impl_->fire<Converged>();
    case MissionEvent::grasped: return impl_->fire<Grasped>();
    case MissionEvent::verified: return impl_->fire<Verified>();
    case MissionEvent::lost: return impl_->fire<Lost>();
    case MissionEvent::backed_off: return impl_->fire<BackedOff>();
    case MissionEvent::infeasible: return impl_->fire<Infeasible>();
    case MissionEvent::repositioned: return impl_->fire<Repositioned>();
    case MissionEvent::contact_lost: return impl_->fire<ContactLost>();
    case MissionEvent::slipped: return impl_->fire<Slipped>();
    case MissionEvent::opened: return impl_->fire<Opened>();
    case MissionEvent::retreated: return impl_->fire<Retreated>();
    case MissionEvent::timeout: return impl_->fire<Timeout>();
    case MissionEvent::fault: return impl_->fire<Fault>();
    case MissionEvent::stopped: return impl_->fire<Stopped>();
  }
  return false;
}

MissionState GraspMissionMachine::state() const { return impl_->ctx.state; }
const MissionCounters& GraspMissionMachine::counters() const { return impl_->ctx.counters; }
const std::string& GraspMissionMachine::reason() const { return impl_->ctx.reason; }
std::optional<MissionState> GraspMissionMachine::failure_state() const { return impl_->ctx.failure_state; }

}  // namespace agarre::sequencing
