// The task file (and the behavior files it includes) changed while the task runs: `apply` and
// the watch apply changed parameters and implementation types at the next cycle; a structural
// change and a file with errors are refused, with a sentence and the file:line, and the task
// runs on as it was.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <string>

#include "hot_swap_support.hpp"

namespace {
namespace fs = std::filesystem;
using namespace agarre;
using agarre::hot_swap_test::Rig;
using agarre::hot_swap_test::RigOptions;
using agarre::hot_swap_test::write_atomically;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

// source (constant 1) -> gain (GAIN) -> smooth.in; smooth is a behavior file beside the task.
// Line 6 holds the gain parameter (the XML error below is put there).
std::string task_xml(const std::string& gain_line, const std::string& gain_type = "demo.gain",
                     const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<task name="file_watch">
  <clock mode="free" period="0.1"/>
  <component id="source" type="demo.ramp"><param name="offset" value="1"/><param name="slope" value="0"/></component>
  <component id="gain" type=")" +
         gain_type + R"(">
    )" + gain_line + R"(
  </component>
  <behavior id="smooth" file="smooth.xml"/>
  <connect from="source.value" to="gain.in"/>
  <connect from="gain.out" to="smooth.in"/>
)" + extra + R"(</task>
)";
}

std::string behavior_xml(const std::string& factor) {
  return R"(<?xml version="1.0"?>
<behavior name="smooth">
  <input name="in" to="scale.in"/>
  <output name="out" from="scale.out"/>
  <component id="scale" type="demo.gain"><param name="gain" value=")" +
         factor + R"("/></component>
</behavior>
)";
}

std::string gain_param(const std::string& value) { return R"(<param name="gain" value=")" + value + R"("/>)"; }

struct TaskFolder {
  explicit TaskFolder(const std::string& name) : dir(agarre::test::scratch_dir(name)) {
    task = (dir / "task.xml").string();
    behavior = (dir / "smooth.xml").string();
    write_atomically(task, task_xml(gain_param("2")));
    write_atomically(behavior, behavior_xml("10"));
  }
  RigOptions options(double watch_period_s) const {
    RigOptions o;
    o.task_file = task;
    o.watch_period_s = watch_period_s;
    return o;
  }
  fs::path dir;
  std::string task, behavior;
};

// Cycles until the hot swap has logged one more record (the watch noticed the file).
const SwapRecord& next_record(Rig& rig, std::vector<SwapRecord>& records) {
  const std::size_t before = rig.swap().records().size();
  REQUIRE(rig.cycle_until([&] { return rig.swap().records().size() > before; }, std::chrono::seconds(5)));
  records = rig.swap().records();
  return records.back();
}

}  // namespace

TEST_CASE("apply: the task file as it is now, changed parameters and types, at the next cycle", "[apply]") {
  TaskFolder folder("hot_swap_apply");
  Rig rig("", folder.options(0.0));
  rig.cycle();
  CHECK(rig.value("gain", "out") == 2.0);
  CHECK(rig.command("apply") == "ok: no change to apply");

  write_atomically(folder.task, task_xml(gain_param("3")));
  rig.cycle();
  CHECK(rig.value("gain", "out") == 2.0);  // not without apply (no watch)
  CHECK(rig.command("apply") == "ok: applied gain (gain=3)");
  rig.cycle();
  CHECK(rig.value("gain", "out") == 3.0);
  CHECK(rig.value("smooth/scale", "out") == 30.0);

  // A parameter removed from the file returns to its default (gain 1) ...
  write_atomically(folder.task, task_xml(""));
  CHECK(rig.command("apply") == "ok: applied gain (gain back to its default)");
  rig.cycle();
  CHECK(rig.value("gain", "out") == 1.0);

  // ... another implementation with the same ports replaces the component ...
  write_atomically(folder.task, task_xml(R"(<param name="alpha" value="0.5"/>)", "demo.lowpass"));
  CHECK(rig.command("apply") == "ok: applied gain (type demo.gain -> demo.lowpass, alpha=0.5)");
  CHECK(rig.type_of("gain") == "demo.lowpass");
  rig.cycle();
  CHECK(rig.value("gain", "out") == 1.0);

  // ... and a behavior file's change is applied to its component.
  write_atomically(folder.behavior, behavior_xml("7"));
  CHECK(rig.command("apply") == "ok: applied smooth/scale (gain=7)");
  rig.cycle();
  CHECK(rig.value("smooth/scale", "out") == 7.0);
}

TEST_CASE("watch: a parameter changed in the task file takes effect at the next cycle after the poll", "[apply][watch]") {
  TaskFolder folder("hot_swap_watch_task");
  Rig rig("", folder.options(0.05));
  rig.cycle();
  CHECK(rig.value("gain", "out") == 2.0);

  std::vector<SwapRecord> records;
  write_atomically(folder.task, task_xml(gain_param("3")));
  const SwapRecord& applied = next_record(rig, records);
  CHECK(applied.source == "watch");
  CHECK(applied.request == "apply " + folder.task);
  CHECK(applied.ok);
  CHECK(applied.result == "ok: applied gain (gain=3)");
  CHECK(applied.cycle == rig.executor().cycle());  // applied after the last cycle ...
  rig.cycle();
  CHECK(rig.value("gain", "out") == 3.0);  // ... the next one runs with it

  // The behavior file is watched as well.
  write_atomically(folder.behavior, behavior_xml("5"));
  CHECK(next_record(rig, records).result == "ok: applied smooth/scale (gain=5)");
  rig.cycle();
  CHECK(rig.value("smooth/scale", "out") == 15.0);
}

TEST_CASE("watch: a structural change or a file with errors is refused and the task runs on", "[apply][watch]") {
  TaskFolder folder("hot_swap_watch_refused");
  Rig rig("", folder.options(0.05));
  rig.cycle();
  std::vector<SwapRecord> records;

  // A component added: the structure is fixed while the task runs.
  write_atomically(folder.task, task_xml(gain_param("4"), "demo.gain", R"(  <component id="extra" type="demo.ramp"/>
)"));
  const SwapRecord& structural = next_record(rig, records);
  CHECK_FALSE(structural.ok);
  CHECK(structural.result ==
        "error: the task's structure changed (component 'extra' added): restart the task to apply it");
  rig.cycle();
  CHECK(rig.value("gain", "out") == 2.0);  // gain=4 came with the structural change: not applied

  // Malformed XML: named by file and line.
  write_atomically(folder.task, task_xml(R"(<param name="gain" value="4"/ >)"));
  const SwapRecord& malformed = next_record(rig, records);
  CHECK_FALSE(malformed.ok);
  CHECK_THAT(malformed.result, StartsWith("error: " + folder.task + " has errors, nothing applied: " + folder.task + ":6: "));
  CHECK_THAT(malformed.result, Contains("malformed XML"));
  rig.cycle();
  CHECK(rig.value("gain", "out") == 2.0);

  // A value the component refuses: named by file and line too.
  write_atomically(folder.task, task_xml(gain_param("lots")));
  const SwapRecord& refused = next_record(rig, records);
  CHECK_FALSE(refused.ok);
  CHECK_THAT(refused.result, StartsWith("error: " + folder.task + ":"));
  CHECK_THAT(refused.result, Contains("parameter 'gain' of 'gain': "));
  CHECK_THAT(refused.result, Contains("nothing applied"));
  rig.cycle();
  CHECK(rig.value("gain", "out") == 2.0);

  // Fixed: applied.
  write_atomically(folder.task, task_xml(gain_param("4")));
  CHECK(next_record(rig, records).result == "ok: applied gain (gain=4)");
  rig.cycle();
  CHECK(rig.value("gain", "out") == 4.0);
}
