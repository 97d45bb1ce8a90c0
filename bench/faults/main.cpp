// agarre-fault-campaign (issue 17): runs the default grasp mission once per fault kind x
// injection point x moment, each with a test.fault spliced into that connection, and tells
// for each whether it ended in a safe state (docs/reliability.md).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "agarre/campaign/runner.hpp"
#include "agarre/faults/fault_plan.hpp"
#include "agarre/faults/fault_verdict.hpp"
#include "agarre/text/atomic_write.hpp"

namespace fs = std::filesystem;
using namespace agarre;

namespace {

// Replaces `file` with `content` (whole or not at all); says why not on stderr.
bool write_whole(const fs::path& file, const std::string& content) {
  const text::FileWrite written = text::write_file_atomically(file, content);
  if (!written.ok) std::cerr << "agarre-fault-campaign: " << written.error << "\n";
  return written.ok;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string w; std::getline(s, w, ',');)
    if (!w.empty()) out.push_back(w);
  return out;
}

fs::path self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

// Keeps the items named in `wanted` ("all": every one), or says which name is unknown.
template <class T, class Name>
std::vector<T> choose(const std::vector<T>& all, const std::string& wanted, Name name, std::string& error) {
  if (wanted == "all") return all;
  std::vector<T> out;
  for (const auto& w : split(wanted)) {
    auto it = std::find_if(all.begin(), all.end(), [&](const T& x) { return name(x) == w; });
    if (it == all.end()) {
      error = "unknown name '" + w + "'";
      return {};
    }
    out.push_back(*it);
  }
  return out;
}

std::string markdown_table(const std::vector<faults::FaultCase>& cases, const std::vector<faults::FaultVerdict>& verdicts) {
  std::string t = "| moment | point (output) | kind | outcome | safe | what | reason |\n|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const auto& v = verdicts[i];
    std::string reason = v.reason;
    std::replace(reason.begin(), reason.end(), '|', '/');
    t += "| " + c.moment.name + " | " + c.point.name + " (`" + c.point.output + "`) | " + c.kind + " | " + v.outcome + " in " +
         v.final_state + " | " + (v.safe ? "yes" : "**no**") + " | " + v.summary + " | " + reason + " |\n";
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs the default grasp mission with one fault injected per run (docs/reliability.md)."};
  std::string task = "tasks/grasp_mission.xml", out = "out/faults", points = "all", kinds = "all", moments = "all", agarre_bin;
  int jobs = 1;
  double timeout_s = 180.0;
  bool collect = false;
  app.add_option("--task", task, "The mission task to inject into")->capture_default_str();
  app.add_option("--out", out, "Output folder: one folder per run, faults.md and faults.json")->capture_default_str();
  app.add_option("--points", points, "Injection points by name (comma-separated), or all")->capture_default_str();
  app.add_option("--kinds", kinds, "Fault kinds (comma-separated), or all")->capture_default_str();
  app.add_option("--moments", moments, "approach, lift, or all")->capture_default_str();
  app.add_option("-j,--jobs", jobs, "Runs at once")->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--timeout", timeout_s, "Wall-clock limit per run, s")->capture_default_str();
  app.add_option("--agarre", agarre_bin, "The agarre executable (default: the one beside this program)");
  app.add_flag("--collect", collect, "Judge the runs already in --out without running anything");
  CLI11_PARSE(app, argc, argv);

  std::string error;
  const auto chosen_points = choose(faults::mission_points(), points, [](const faults::InjectionPoint& p) { return p.name; }, error);
  const auto chosen_kinds = choose(faults::fault_kinds(), kinds, [](const std::string& k) { return k; }, error);
  // The moments come from a clean run of the same task (a fault that never acts), so that they
  // follow the mission's own timeline.
  const fs::path agarre = agarre_bin.empty() ? self_dir() / "agarre" : fs::absolute(agarre_bin);
  const fs::path reference = fs::path(out) / "reference";
  if (!collect) {
    fs::create_directories(reference);
    faults::FaultCase none{{"none", faults::mission_points().front().output, faults::Carries::other}, "drop", {"never", 1e9}};
    if (!write_whole(reference / "task.xml", faults::fault_task(task, none).xml)) return 1;
    std::printf("a clean run for the mission's timeline...\n");
    std::fflush(stdout);
    campaign::run_jobs({{{agarre.string(), "run", (reference / "task.xml").string(), "-q", "--out", reference.string()},
                         (reference / "log.txt").string(), timeout_s}},
                       1, [](std::size_t, const campaign::JobOutcome&) {});
  }
  auto timeline = faults::moments_from_report(reference / "report.json");
  for (const auto& m : timeline) std::printf("moment %s from %.2f s\n", m.name.c_str(), m.from_s);
  const auto chosen_moments = choose(timeline, moments, [](const faults::Moment& m) { return m.name; }, error);
  if (!error.empty()) {
    std::cerr << "agarre-fault-campaign: " << error << " (points: ";
    for (const auto& p : faults::mission_points()) std::cerr << "'" << p.name << "' ";
    std::cerr << "; kinds: throw, hang, nan, inf, absurd, drop, stale, delay; moments: approach, lift)\n";
    return 2;
  }
  const auto cases = faults::fault_cases(chosen_points, chosen_kinds, chosen_moments);
  std::vector<campaign::Job> list;
  for (const auto& c : cases) {
    const fs::path dir = fs::path(out) / c.id();
    fs::create_directories(dir);
    const auto text = faults::fault_task(task, c);
    if (!text.error.empty()) {
      std::cerr << "agarre-fault-campaign: " << text.error << "\n";
      return 2;
    }
    if (!write_whole(dir / "task.xml", text.xml)) return 1;
    list.push_back({{agarre.string(), "run", (dir / "task.xml").string(), "-q", "--out", dir.string()}, (dir / "log.txt").string(), timeout_s});
  }
  std::vector<int> exit_codes(cases.size(), -1);
  if (!collect) {
    std::size_t finished = 0;
    campaign::run_jobs(list, jobs, [&](std::size_t i, const campaign::JobOutcome& o) {
      exit_codes[i] = o.exit_code;
      std::printf("[%zu/%zu] %s: exit %d%s, %.1f s\n", ++finished, cases.size(), cases[i].id().c_str(), o.exit_code,
                  o.timed_out ? " (killed on the timeout)" : "", o.wall_s);
      std::fflush(stdout);
    });
  }
  std::vector<faults::FaultVerdict> verdicts;
  nlohmann::json j = nlohmann::json::array();
  std::size_t safe = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path dir = fs::path(out) / cases[i].id();
    verdicts.push_back(faults::judge(dir / "report.json", dir / "series.csv", cases[i].moment.from_s, cases[i].point.is_arm_command));
    const auto& v = verdicts.back();
    safe += v.safe ? 1 : 0;
    j.push_back({{"id", cases[i].id()}, {"point", cases[i].point.name}, {"output", cases[i].point.output}, {"kind", cases[i].kind},
                 {"moment", cases[i].moment.name}, {"outcome", v.outcome}, {"final_state", v.final_state}, {"reason", v.reason},
                 {"safe", v.safe}, {"summary", v.summary}, {"exit_code", exit_codes[i]},
                 {"arm_motion_last_mm", v.series.arm_motion_last_mm}, {"held_at_fault", v.series.held_at_fault},
                 {"held_at_end", v.series.held_at_end}});
  }
  const std::string table = markdown_table(cases, verdicts);
  if (!write_whole(fs::path(out) / "faults.md", table) || !write_whole(fs::path(out) / "faults.json", j.dump(2) + "\n")) return 1;
  std::printf("%zu of %zu runs ended safe; the table: %s\n", safe, cases.size(), (fs::path(out) / "faults.md").c_str());
  return safe == cases.size() ? 0 : 1;
}
