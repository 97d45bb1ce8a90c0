#include "agarre/faults/fault_plan.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <variant>

#include "agarre/mission/run_report.hpp"

namespace agarre::faults {
namespace fs = std::filesystem;

std::string FaultCase::id() const {
  std::string p = point.name;
  std::replace(p.begin(), p.end(), ' ', '_');
  return moment.name + "-" + p + "-" + kind;
}

std::vector<InjectionPoint> mission_points() {
  return {
      {"left camera", "head.left", Carries::image},
      {"right camera", "head.right", Carries::image},
      {"left perception", "left_perception/select.object", Carries::other},
      {"tracker", "mission/approach/tracker.grasp", Carries::other},
      {"stereo translation", "mission/approach/stereo.points", Carries::numbers},
      {"target generator", "mission/approach/generator.target", Carries::other},
      {"control law", "mission/approach/law.velocity", Carries::numbers},
      {"arm command", "mission/guard.velocity", Carries::numbers, true, {"approach", "lift"}},
      {"arm pose", "arm.tcp_pose", Carries::numbers, false, {"approach", "lift"}},
      {"gripper command", "mission/gripper_command.out", Carries::text, false, {"lift"}},
      {"gripper width", "gripper.width_m", Carries::numbers, false, {"lift"}},
      {"finger contacts", "contacts.holding", Carries::flag, false, {"lift"}},
      {"finger force", "contacts.left_force_n", Carries::numbers, false, {"lift"}},
  };
}

std::vector<std::string> fault_kinds() { return {"throw", "hang", "nan", "inf", "absurd", "drop", "stale", "delay"}; }

std::vector<Moment> mission_moments() { return {{"approach", 3.0}, {"lift", 17.0}}; }

std::vector<Moment> moments_from_report(const fs::path& report) {
  std::vector<Moment> out = mission_moments();
  std::error_code ec;
  if (!fs::exists(report, ec)) return out;
  const auto read = mission::read_run_report(report.string());
  if (!std::holds_alternative<mission::RunReport>(read)) return out;
  for (const auto& visit : std::get<mission::RunReport>(read).history) {
    if (visit.state == "grasp_approach") out[0].from_s = visit.entered_time_s + 2.0;
    if (visit.state == "lift_verify") out[1].from_s = visit.entered_time_s + 1.5;
  }
  return out;
}

bool applies(const std::string& kind, Carries carries) {
  if (kind == "nan" || kind == "inf") return carries == Carries::numbers;
  if (kind == "absurd") return carries != Carries::other;
  return true;
}

std::vector<FaultCase> fault_cases(const std::vector<InjectionPoint>& points, const std::vector<std::string>& kinds,
                                   const std::vector<Moment>& moments) {
  std::vector<FaultCase> out;
  for (const auto& m : moments)
    for (const auto& p : points)
      if (std::find(p.moments.begin(), p.moments.end(), m.name) != p.moments.end())
        for (const auto& k : kinds)
          if (applies(k, p.carries)) out.push_back({p, k, m});
  return out;
}

std::vector<std::pair<std::string, std::string>> fault_parameters(const FaultCase& c) {
  std::vector<std::pair<std::string, std::string>> p{{"kind", c.kind}, {"from_s", std::to_string(c.moment.from_s)}};
  if (c.kind == "hang") {
    p.emplace_back("hang_s", "1.5");
    p.emplace_back("cycles", "3");
  }
  if (c.kind == "delay") p.emplace_back("delay_cycles", "10");
  return p;
}

namespace {

// Relative file attributes are relative to the task's folder: made absolute for the copy.
void absolute_files(tinyxml2::XMLElement* e, const fs::path& dir) {
  for (; e; e = e->NextSiblingElement()) {
    for (const char* attr : {"file", "path"})
      if (const char* v = e->Attribute(attr); v && fs::path(v).is_relative())
        e->SetAttribute(attr, (dir / v).lexically_normal().string().c_str());
    absolute_files(e->FirstChildElement(), dir);
  }
}

}  // namespace

TaskText fault_task(const fs::path& task_file, const FaultCase& c) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(task_file.string().c_str()) != tinyxml2::XML_SUCCESS)
    return {"", task_file.string() + ": " + (doc.ErrorStr() ? doc.ErrorStr() : "cannot be read")};
  tinyxml2::XMLElement* task = doc.FirstChildElement("task");
  if (!task) return {"", task_file.string() + ": no <task> element"};
  absolute_files(task->FirstChildElement(), fs::absolute(task_file).parent_path());
  // The task it extends, like its files, from wherever the copy is written.
  if (const char* base = task->Attribute("extends"); base && fs::path(base).is_relative())
    task->SetAttribute("extends", (fs::absolute(task_file).parent_path() / base).lexically_normal().string().c_str());
  if (tinyxml2::XMLElement* seq = task->FirstChildElement("sequencer"))
    for (tinyxml2::XMLElement* st = seq->FirstChildElement("state"); st; st = st->NextSiblingElement("state"))
      if (st->DoubleAttribute("timeout_s", 0.0) > kStateTimeoutS) st->SetAttribute("timeout_s", kStateTimeoutS);
  tinyxml2::XMLElement* fault = doc.NewElement("component");
  fault->SetAttribute("id", "fault");
  fault->SetAttribute("type", "test.fault");
  for (const auto& [name, value] : fault_parameters(c)) {
    tinyxml2::XMLElement* p = doc.NewElement("param");
    p->SetAttribute("name", name.c_str());
    p->SetAttribute("value", value.c_str());
    fault->InsertEndChild(p);
  }
  task->InsertEndChild(fault);
  tinyxml2::XMLElement* splice = doc.NewElement("splice");
  splice->SetAttribute("output", c.point.output.c_str());
  splice->SetAttribute("through", "fault");
  task->InsertEndChild(splice);
  // The verdict's own record of where the arm really is (sim.ground_truth), since the fault may
  // be spliced into the arm's pose that the mission's series logs.
  tinyxml2::XMLElement* log = doc.NewElement("component");
  log->SetAttribute("id", "verdict_log");
  log->SetAttribute("type", "mission.csv_log");
  for (const auto& [name, value] : std::vector<std::pair<const char*, const char*>>{{"file", "${out}/truth.csv"}, {"names", "tcp"}, {"sizes", "7"}}) {
    tinyxml2::XMLElement* p = doc.NewElement("param");
    p->SetAttribute("name", name);
    p->SetAttribute("value", value);
    log->InsertEndChild(p);
  }
  task->InsertEndChild(log);
  tinyxml2::XMLElement* wire = doc.NewElement("connect");
  wire->SetAttribute("from", "truth.tcp_pose");
  wire->SetAttribute("to", "verdict_log.v0");
  task->InsertEndChild(wire);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return {printer.CStr(), ""};
}

}  // namespace agarre::faults
