// The fault campaign's plan (issue 17, docs/reliability.md): which connection of the default
// mission gets which fault, when; and the task file that splices a test.fault into it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace agarre::faults {

// What a connection carries, for which kinds of fault apply (NaN needs numbers).
enum class Carries { numbers, image, text, flag, other };

struct InjectionPoint {
  std::string name;    // short, for tables: "left camera"
  std::string output;  // node path and output port: "head.left"
  Carries carries = Carries::other;
  // The arm's own command: a non-finite value there is the fault itself, which the arm refuses;
  // elsewhere one reaching the arm is a failure of the chain.
  bool is_arm_command = false;
  // The moments at which a fault here matters: the perception chain during the approach, the
  // gripper and the contacts while an object is held, the arm in both.
  std::vector<std::string> moments{"approach"};
};

struct Moment {
  std::string name;  // "approach", "lift"
  double from_s = 0.0;
};

struct FaultCase {
  InjectionPoint point;
  std::string kind;  // a test.fault kind
  Moment moment;
  std::string id() const;  // a folder name: "lift-left_camera-nan"
};

// The points of the default mission (tasks/grasp_mission.xml) that matter: both cameras,
// perception, the tracker (grasp search and tracking), stereo translation, target, law, the
// arm's command and pose, the gripper's command and width, the finger contacts.
std::vector<InjectionPoint> mission_points();
std::vector<std::string> fault_kinds();
// The approach (from 3 s) and the lift with the object held (from 17 s), of the default scene.
std::vector<Moment> mission_moments();
// The same moments from a clean run's report (report.json): 2 s into grasp_approach, 1.5 s into
// lift_verify (the object is then up); the defaults when the report lacks a state.
std::vector<Moment> moments_from_report(const std::filesystem::path& report);

// False for a kind a connection cannot carry (NaN on a text).
bool applies(const std::string& kind, Carries carries);
// Every applicable (point, kind, moment).
std::vector<FaultCase> fault_cases(const std::vector<InjectionPoint>& points, const std::vector<std::string>& kinds,
                                   const std::vector<Moment>& moments);

// The test.fault's parameters for a case: persistent from the moment on, except a hang (three
// cycles of 1.5 s: past the executor's 1 s step deadline).
std::vector<std::pair<std::string, std::string>> fault_parameters(const FaultCase& c);

// The task `task_file` with the fault spliced in: file attributes made absolute so that the
// copy runs from anywhere, and the sequencer's state timeouts capped at kStateTimeoutS (a fault
// that leaves a state stuck is then told in 15 s, not 40). An error message when the task cannot
// be read or parsed.
inline constexpr double kStateTimeoutS = 15.0;
struct TaskText {
  std::string xml;
  std::string error;
};
TaskText fault_task(const std::filesystem::path& task_file, const FaultCase& c);

}  // namespace agarre::faults
