// test.fault spliced into a connection by <splice> (docs/reliability.md): each kind on a ramp
// of numbers, the executor's step deadline, and the errors of <splice> and of the expansion
// limit.
#include <catch2/catch.hpp>

#include <cmath>

#include "agarre/types/image.hpp"
#include "test_support.hpp"

using namespace agarre;
using namespace agarre::test;

namespace {

// demo.ramp -> demo.gain (x1), with a test.fault of `kind` spliced into the ramp's output
// from cycle 3; returns what the gain put out over 8 cycles (-999 for absent) and the failures.
struct Seen {
  std::vector<double> values;
  std::vector<StepFailure> failures;
};
Seen run_with_fault(const std::string& fault_params, const std::string& executor = "", const std::string& from_cycle = "3") {
  auto l = load_text(R"(<task name="f"><clock mode="free" period="0.1"/>)" + executor + R"(
    <component id="src" type="demo.ramp"><param name="amplitude" value="1"/><param name="frequency_hz" value="0.1"/></component>
    <component id="gain" type="demo.gain"><param name="gain" value="1"/></component>
    <connect from="src.value" to="gain.in"/>
    <component id="fault" type="test.fault"><param name="from_cycle" value=")" + from_cycle + R"("/>)" + fault_params + R"(</component>
    <splice output="src.value" through="fault"/>
  </task>)");
  INFO(l.errors());
  REQUIRE(l.task);
  Executor ex(*l.task);
  REQUIRE(ex.start());
  Seen s;
  for (int i = 0; i < 8; ++i) {
    ex.step_cycle(i * 0.1);
    const double* v = output_value<double>(*l.task, "gain", "out");
    s.values.push_back(v ? *v : -999.0);
  }
  s.failures = ex.failures();
  ex.stop();
  return s;
}

// The values without a fault (a window that never opens), computed once inside a test.
const std::vector<double>& clean() {
  static const std::vector<double> values =
      run_with_fault(R"(<param name="kind" value="drop"/>)", "", "1000").values;
  return values;
}

}  // namespace

TEST_CASE("a spliced fault passes values on unchanged before its window", "[fault]") {
  REQUIRE(clean().size() == 8);
  CHECK(clean()[1] != clean()[2]);  // a ramp: each cycle differs
  const auto s = run_with_fault(R"(<param name="kind" value="nan"/>)");
  for (int i = 0; i < 3; ++i) CHECK(s.values[i] == clean()[i]);
  for (int i = 3; i < 8; ++i) CHECK(std::isnan(s.values[i]));
}

TEST_CASE("each kind of fault does what it says", "[fault]") {
  SECTION("throw: the fault's step fails, the consumer sees absence") {
    const auto s = run_with_fault(R"(<param name="kind" value="throw"/><param name="cycles" value="2"/>)");
    CHECK(s.values[3] == -999.0);
    CHECK(s.values[4] == -999.0);
    CHECK(s.values[5] == clean()[5]);  // the window of two cycles is over
    REQUIRE(s.failures.size() == 2);
    CHECK(s.failures[0].component == "fault");
    CHECK(s.failures[0].cycle == 3);
    CHECK_THAT(s.failures[0].what, Catch::Contains("injected fault (test.fault, kind throw) at cycle 3"));
  }
  SECTION("inf and absurd") {
    CHECK(std::isinf(run_with_fault(R"(<param name="kind" value="inf"/>)").values[4]));
    CHECK(run_with_fault(R"(<param name="kind" value="absurd"/><param name="absurd_value" value="-7e9"/>)").values[4] == -7e9);
  }
  SECTION("drop: absent from the window on") {
    const auto s = run_with_fault(R"(<param name="kind" value="drop"/>)");
    CHECK(s.values[2] == clean()[2]);
    for (int i = 3; i < 8; ++i) CHECK(s.values[i] == -999.0);
  }
  SECTION("stale: the last value before the window, repeated") {
    const auto s = run_with_fault(R"(<param name="kind" value="stale"/>)");
    for (int i = 3; i < 8; ++i) CHECK(s.values[i] == clean()[2]);
  }
  SECTION("delay: each value arrives delay_cycles late, absent until then") {
    const auto s = run_with_fault(R"(<param name="kind" value="delay"/><param name="delay_cycles" value="2"/>)");
    CHECK(s.values[3] == -999.0);
    CHECK(s.values[4] == -999.0);
    CHECK(s.values[5] == clean()[3]);
    CHECK(s.values[7] == clean()[5]);
  }
  SECTION("probability: a seeded subset of the window's cycles, the same for a seed") {
    const std::string p = R"(<param name="kind" value="drop"/><param name="probability" value="0.5"/><param name="seed" value="7"/>)";
    const auto a = run_with_fault(p), b = run_with_fault(p);
    CHECK(a.values == b.values);
    const auto dropped = std::count(a.values.begin() + 3, a.values.end(), -999.0);
    CHECK(dropped > 0);
    CHECK(dropped < 5);
  }
}

TEST_CASE("a step past the executor's deadline fails, and its outputs are dropped", "[fault][watchdog]") {
  const auto s = run_with_fault(R"(<param name="kind" value="hang"/><param name="hang_s" value="0.3"/><param name="cycles" value="1"/>)",
                                R"(<executor step_deadline="0.1"/>)");
  CHECK(s.values[3] == -999.0);
  CHECK(s.values[4] == clean()[4]);
  REQUIRE(s.failures.size() == 1);
  CHECK(s.failures[0].component == "fault");
  CHECK_THAT(s.failures[0].what, Catch::StartsWith("overran its deadline: the step took 0.3"));
  CHECK_THAT(s.failures[0].what, Catch::EndsWith("(deadline 0.10 s, <executor step_deadline>)"));
}

TEST_CASE("an instance's first step may take longer than the deadline (one-time work); its second may not", "[fault][watchdog]") {
  const auto s = run_with_fault(R"(<param name="kind" value="hang"/><param name="hang_s" value="0.3"/><param name="cycles" value="2"/>)",
                                R"(<executor step_deadline="0.1"/>)", "0");
  CHECK(s.values[0] == clean()[0]);  // the first step hung 0.3 s and its value still went on
  CHECK(s.values[1] == -999.0);
  REQUIRE(s.failures.size() == 1);
  CHECK(s.failures[0].cycle == 1);
  CHECK_THAT(s.failures[0].what, Catch::StartsWith("overran its deadline"));
}

TEST_CASE("a fault refuses a kind its connection cannot carry, naming the kind and the type", "[fault]") {
  auto l = load_text(R"(<task name="f"><clock mode="free"/>
    <component id="camera" type="demo.image_source"/>
    <component id="invert" type="demo.invert"/>
    <connect from="camera.image" to="invert.image"/>
    <component id="fault" type="test.fault"><param name="kind" value="nan"/></component>
    <splice output="camera.image" through="fault"/>
  </task>)");
  INFO(l.errors());
  REQUIRE(l.task);
  Executor ex(*l.task);
  const auto st = ex.start();
  REQUIRE_FALSE(st);
  CHECK_THAT(st.message, Catch::Contains("kind 'nan' on input 'in': values of type agarre.Image cannot hold NaN or infinity"));
}

TEST_CASE("an absurd image is a saturated frame, the producer's own frame untouched", "[fault]") {
  auto l = load_text(R"(<task name="f"><clock mode="free"/>
    <component id="camera" type="demo.image_source"/>
    <component id="mean" type="demo.mean_level"/>
    <component id="own" type="demo.mean_level"/>
    <connect from="camera.image" to="mean.image"/>
    <connect from="camera.image" to="own.image"/>
    <component id="fault" type="test.fault"><param name="kind" value="absurd"/></component>
    <splice output="camera.image" through="fault"/>
  </task>)");
  INFO(l.errors());
  REQUIRE(l.task);
  Executor ex(*l.task);
  REQUIRE(ex.start());
  ex.step_cycle(0.0);
  // The splice takes every consumer: both read the fault's saturated frame.
  CHECK(*output_value<double>(*l.task, "mean", "mean") == Approx(255.0));
  CHECK(*output_value<double>(*l.task, "own", "mean") == Approx(255.0));
  const auto* camera = l.task->nodes()[l.task->find("camera")].component->find_output("image");
  CHECK(static_cast<const TypedSlot<Image>*>(camera->slot())->value.pixels.at<unsigned char>(0, 0) < 255);
  ex.stop();
}

TEST_CASE("splice errors name the element's line and what is wrong", "[fault][xml]") {
  const auto errors = [](const std::string& splice) {
    return load_text(R"(<task name="f">
  <component id="src" type="demo.ramp"/>
  <component id="gain" type="demo.gain"/>
  <connect from="src.value" to="gain.in"/>
  <component id="fault" type="test.fault"/>
  )" + splice + "\n</task>", "splice.xml")
        .errors();
  };
  CHECK_THAT(errors(R"(<splice output="scr.value" through="fault"/>)"),
             Catch::Contains("splice.xml:6: error: splice: no component named 'scr' in this task (did you mean 'src'?)"));
  CHECK_THAT(errors(R"(<splice output="src.value" through="faults"/>)"),
             Catch::Contains("splice.xml:6: error: splice: 'through' names no component of the task itself: 'faults'"));
  CHECK_THAT(errors(R"(<splice output="gain.out" through="fault"/>)"),
             Catch::Contains("splice.xml:6: error: splice: output gain.out feeds no connection"));
  CHECK_THAT(errors(R"(<splice output="src" through="fault"/>)"), Catch::Contains("'output' must be 'component.port', got 'src'"));
}

TEST_CASE("a task whose composites would expand past the limit is refused before it is expanded", "[xml][limits]") {
  // 25 files, each including the next twice: 2^25 components if expanded.
  const std::string dir = scratch_dir("expansion_bomb");
  for (int k = 0; k < 25; ++k) {
    const std::string next = k + 1 < 25 ? "b" + std::to_string(k + 1) + ".xml" : "";
    std::string body = next.empty() ? R"(<component id="g" type="demo.gain"/>)"
                                    : R"(<behavior id="x" file=")" + next + R"("/><behavior id="y" file=")" + next + R"("/>)";
    write_file(dir + "/b" + std::to_string(k) + ".xml", "<behavior name=\"b\">" + body + "</behavior>");
  }
  const std::string task = write_file(dir + "/task.xml", R"(<task name="bomb"><behavior id="top" file="b0.xml"/></task>)");
  const auto l = load_file(task);
  CHECK_FALSE(l.task);
  CHECK_THAT(l.errors(), Catch::Contains("task.xml:1: error: the task expands to more than 20000 components (composite 'top', file b0.xml"));
}
