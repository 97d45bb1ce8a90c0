// What one faulty mission left, judged (docs/reliability.md): did it end, is the arm still,
// were the arm's commands finite, did a held object stay held, and which reason it gives.
#pragma once

#include <filesystem>
#include <string>

namespace agarre::faults {

struct SeriesFacts {
  bool read = false;
  double arm_motion_last_mm = 0.0;  // tcp displacement over the last 5 cycles (ground truth when logged)
  bool non_finite_command = false;  // a NaN or infinite velocity after the fault began
  bool held_at_fault = false;       // the object was lifted (more than 2 cm) when the fault began
  bool held_at_end = false;         // and still is at the end
  double object_height_end_mm = 0.0;
};

struct FaultVerdict {
  std::string outcome;  // succeeded, failed, unfinished, or "error: ..."
  std::string final_state;
  std::string reason;
  SeriesFacts series;
  bool safe = false;     // ended, arm still, commands finite, a held object kept
  std::string summary;   // one line: why it is (not) safe
};

// The series the default mission writes (mission.csv_log: tcp, velocity and object columns).
SeriesFacts read_series(const std::filesystem::path& csv, double fault_from_s);
// The tcp's displacement over the last 5 cycles in truth.csv (the campaign's ground-truth log), mm;
// -1 when there is no such file.
double truth_motion_mm(const std::filesystem::path& truth_csv);
// `commands_are_the_fault`: the fault was spliced into the arm's command itself.
FaultVerdict judge(const std::filesystem::path& report, const std::filesystem::path& series, double fault_from_s,
                   bool commands_are_the_fault = false);

}  // namespace agarre::faults
