// The grasp-mission machine alone (plugins/sequencing/mission): every transition, the guards on
// the recovery counters, and the events each state ignores.
#include <catch2/catch.hpp>

#include "agarre/sequencing/grasp_mission_machine.hpp"

using namespace agarre::sequencing;
using E = MissionEvent;
using S = MissionState;

namespace {

// Fires the events in turn; returns the state names visited after each, as "a b c".
std::string drive(GraspMissionMachine& m, std::initializer_list<E> events) {
  std::string out;
  for (E e : events) {
    m.process(e);
    out += (out.empty() ? "" : " ") + std::string(name(m.state()));
  }
  return out;
}

// The events from pre_position that reach `target`.
std::vector<E> path_to(S target) {
  switch (target) {
    case S::pre_position: return {};
    case S::grasp_approach: return {E::positioned};
    case S::final_close: return {E::positioned, E::converged};
    case S::lift_verify: return {E::positioned, E::converged, E::grasped};
    case S::re_acquire: return {E::positioned, E::lost};
    case S::re_position: return {E::positioned, E::infeasible};
    case S::reopen: return {E::positioned, E::converged, E::contact_lost};
    case S::retreat: return {E::positioned, E::converged, E::contact_lost, E::opened};
    default: return {};
  }
}

}  // namespace

TEST_CASE("the grasp mission's normal path ends in succeeded", "[machine]") {
  GraspMissionMachine m({});
  m.start();
  CHECK(m.state() == S::pre_position);
  CHECK(drive(m, {E::positioned, E::converged, E::grasped, E::verified}) == "grasp_approach final_close lift_verify succeeded");
  CHECK(m.reason() == "object lifted and verified");
  CHECK_FALSE(m.process(E::fault));  // a terminal state ignores everything
  CHECK(m.state() == S::succeeded);
}

TEST_CASE("object lost: re_acquire, then pre_position; beyond max_reacquire, safe_stop and failed", "[machine]") {
  GraspMissionMachine m({2, 1, 3});
  m.start();
  CHECK(drive(m, {E::positioned, E::lost, E::backed_off, E::positioned}) == "grasp_approach re_acquire pre_position grasp_approach");
  CHECK(m.counters().reacquired == 1);
  CHECK(drive(m, {E::lost}) == "safe_stop");
  CHECK(m.reason() == "'lost' in grasp_approach after 1 recovery (max_reacquire = 1)");
  CHECK(drive(m, {E::stopped}) == "failed");
}

TEST_CASE("target infeasible: re_position, then pre_position; beyond max_reposition, safe_stop", "[machine]") {
  GraspMissionMachine m({2, 3, 2});
  m.start();
  CHECK(drive(m, {E::positioned, E::infeasible, E::repositioned}) == "grasp_approach re_position pre_position");
  CHECK(drive(m, {E::positioned, E::infeasible, E::repositioned, E::positioned, E::infeasible}) ==
        "grasp_approach re_position pre_position grasp_approach safe_stop");
  CHECK(m.counters().repositioned == 2);
  CHECK(m.reason() == "'infeasible' in grasp_approach after 2 recoveries (max_reposition = 2)");
}

TEST_CASE("contact lost or slipped: reopen, retreat, approach again, max_retries times, then failed", "[machine]") {
  GraspMissionMachine m({2, 3, 3});
  m.start();
  CHECK(drive(m, {E::positioned, E::converged, E::contact_lost, E::opened, E::retreated}) ==
        "grasp_approach final_close reopen retreat grasp_approach");
  CHECK(drive(m, {E::converged, E::grasped, E::slipped, E::opened, E::retreated}) ==
        "final_close lift_verify reopen retreat grasp_approach");
  CHECK(m.counters().retries == 2);
  CHECK(drive(m, {E::converged, E::grasped, E::contact_lost}) == "final_close lift_verify safe_stop");
  CHECK(m.reason() == "'contact_lost' in lift_verify after 2 recoveries (max_retries = 2)");
  CHECK(drive(m, {E::timeout}) == "failed");  // safe_stop's own timeout ends it too
}

TEST_CASE("max_retries = 0 gives up at the first slip", "[machine]") {
  GraspMissionMachine m({0, 3, 3});
  m.start();
  CHECK(drive(m, {E::positioned, E::converged, E::grasped, E::slipped}) == "grasp_approach final_close lift_verify safe_stop");
}

TEST_CASE("a timeout or a fault in any state of the mission goes to safe_stop, then failed when it stops or times out", "[machine]") {
  for (S s : {S::pre_position, S::grasp_approach, S::final_close, S::lift_verify, S::re_acquire, S::re_position, S::reopen,
              S::retreat}) {
    for (E e : {E::timeout, E::fault}) {
      GraspMissionMachine m({});
      m.start();
      for (E step : path_to(s)) REQUIRE(m.process(step));
      REQUIRE(m.state() == s);
      INFO(name(e) << " in " << name(s));
      CHECK(m.process(e));
      CHECK(m.state() == S::safe_stop);
      CHECK(m.reason() == "'" + std::string(name(e)) + "' in " + name(s));
      for (E end : {E::stopped, E::timeout}) {
        GraspMissionMachine again({});
        again.start();
        for (E step : path_to(s)) again.process(step);
        again.process(e);
        CHECK(again.process(end));
        CHECK(again.state() == S::failed);
      }
      // A fault inside the safe stop (the same failure, persisting) does not end it, nor
      // change the reason.
      CHECK_FALSE(m.process(E::fault));
      CHECK(m.state() == S::safe_stop);
      CHECK(m.reason() == "'" + std::string(name(e)) + "' in " + name(s));
    }
  }
}

TEST_CASE("each state ignores the events it has no transition for", "[machine]") {
  GraspMissionMachine m({});
  m.start();
  for (E e : {E::converged, E::grasped, E::verified, E::lost, E::backed_off, E::infeasible, E::repositioned, E::contact_lost,
              E::slipped, E::opened, E::retreated, E::stopped}) {
    INFO(name(e));
    CHECK_FALSE(m.process(e));
    CHECK(m.state() == S::pre_position);
  }
  m.process(E::positioned);
  CHECK_FALSE(m.process(E::slipped));  // slipping is a lift's problem
  CHECK_FALSE(m.process(E::stopped));
  CHECK(m.state() == S::grasp_approach);
}

TEST_CASE("start() begins a new mission with the counters at zero", "[machine]") {
  GraspMissionMachine m({1, 1, 1});
  m.start();
  drive(m, {E::positioned, E::lost, E::backed_off});
  CHECK(m.counters().reacquired == 1);
  m.start();
  CHECK(m.state() == S::pre_position);
  CHECK(m.counters().reacquired == 0);
  CHECK(m.reason().empty());
  CHECK(drive(m, {E::positioned, E::lost}) == "grasp_approach re_acquire");
}
