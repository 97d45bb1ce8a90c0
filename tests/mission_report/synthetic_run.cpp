// The synthetic run of synthetic_run.hpp: the grasp points converge exponentially to fixed
// targets, the screw decays with them, the forces rise at the close, the object rises at the lift.
#include "synthetic_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "test_support.hpp"

namespace agarre::mission::test {

std::string synthetic_series(int rows) {
  std::string text = "cycle,time_s";
  for (int i = 0; i < 7; ++i) text += ",tcp_" + std::to_string(i);
  for (int i = 0; i < 8; ++i) text += ",error_" + std::to_string(i);
  for (int i = 0; i < 6; ++i) text += ",velocity_" + std::to_string(i);
  for (int i = 0; i < 7; ++i) text += ",object_" + std::to_string(i);
  for (int i = 0; i < 4; ++i) text += ",left_target_" + std::to_string(i);
  for (int i = 0; i < 4; ++i) text += ",right_target_" + std::to_string(i);
  text += ",left_force,right_force,max_error_px,width,law,phase,grasp\n";
  const double left_target[] = {270, 440, 530, 440}, right_target[] = {110, 440, 370, 440};
  char cell[64];
  for (int c = 0; c < rows; ++c) {
    const double t = 0.04 * c;
    const bool approach = t >= 0.4 && t < 2.0, lift = t >= 3.0;
    const double decay = std::exp(-2.0 * (t - 0.4));
    auto add = [&](double v) {
      std::snprintf(cell, sizeof cell, ",%.9g", v);
      text += cell;
    };
    text += std::to_string(c);
    add(t);
    add(0.45), add(0.0), add(0.3 - 0.01 * t), add(1), add(0), add(0), add(0);
    for (int i = 0; i < 8; ++i)
      if (approach) add((i % 2 ? -60.0 : 80.0) * decay);
      else text += ",";
    for (int i = 0; i < 6; ++i) add(approach ? (i < 3 ? 0.05 : 0.2) * decay * (i % 2 ? -1 : 1) : 0.0);
    add(0.45), add(0.05), add(lift ? 0.1 * (t - 3.0) : 0.0), add(0), add(0), add(0), add(1);
    for (double v : left_target) approach ? add(v) : void(text += ",");
    for (double v : right_target) approach ? add(v) : void(text += ",");
    add(t >= 2.5 ? 4.0 : 0.0), add(t >= 2.5 ? 3.8 : 0.0);
    if (approach) add(100.0 * decay);
    else text += ",";
    add(t >= 2.5 ? 0.056 : 0.09);
    text += approach ? ",\"running: error, gain \"\"1\"\"\"" : ",";
    text += t >= 2.0 && t < 3.0 ? ",\"above: grasp 55 mm wide\"" : ",";
    text += approach ? ",\"squeezing, quality 0.209, 0/5 fail; g 0.6 px, opening 69.5 px\"\n" : ",\n";
  }
  return text;
}

std::string synthetic_report() {
  return R"({
  "task": "synthetic_mission", "file": "tasks/synthetic.xml", "cycles": 100, "task_time_s": 4.0, "wall_time_s": 1.5,
  "stop_reason": "sequencer reached 'succeeded'", "outcome": "succeeded",
  "signals": [{"component": "mission/pre", "name": "positioned", "detail": "object at (320, 240) px", "cycle": 10, "time_s": 0.4}],
  "sequencer": {"name": "sequencer", "type": "sequencing.grasp_mission", "outcome": "succeeded", "reason": "object lifted and verified",
    "final_state": "succeeded", "history": [
      {"state": "pre_position", "entered_cycle": 0, "entered_time_s": 0.0, "left_cycle": 10, "left_time_s": 0.4, "event": "positioned",
       "signal": "positioned", "component": "mission/pre", "detail": "object at (320, 240) px", "to": "grasp_approach"},
      {"state": "grasp_approach", "entered_cycle": 10, "entered_time_s": 0.4, "left_cycle": 50, "left_time_s": 2.0, "event": "converged",
       "signal": "converged", "component": "mission/approach/law", "detail": "converged: error 2.4 px", "to": "final_close"},
      {"state": "final_close", "entered_cycle": 50, "entered_time_s": 2.0, "left_cycle": 75, "left_time_s": 3.0, "event": "grasped",
       "signal": "grasped", "component": "mission/close", "detail": "both fingers press the object, 56 mm apart", "to": "lift_verify"},
      {"state": "lift_verify", "entered_cycle": 75, "entered_time_s": 3.0, "left_cycle": 99, "left_time_s": 3.96, "event": "verified",
       "signal": "verified", "component": "mission/lift", "detail": "'toy' lifted <100 mm> & held", "to": "succeeded"},
      {"state": "succeeded", "entered_cycle": 99, "entered_time_s": 3.96}]}
}
)";
}

std::string write_text(const std::string& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

std::string synthetic_run_folder(const std::string& name, bool with_report) {
  const auto dir = std::filesystem::path(agarre::test::test_binary_dir()) / "mission_report_runs" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_text((dir / "series.csv").string(), synthetic_series());
  if (with_report) write_text((dir / "report.json").string(), synthetic_report());
  return dir.string();
}

}  // namespace agarre::mission::test
