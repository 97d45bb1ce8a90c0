// `swap` and `set` between two cycles of a running task: the new code runs from the next cycle,
// parameters are carried over by name (those that do not fit are reported), state is handed
// over, and every refused request leaves the old instance running untouched.
#include <catch2/catch.hpp>

#include <string>

#include "hot_swap_support.hpp"

namespace {
using namespace agarre;
using agarre::hot_swap_test::Rig;
using agarre::hot_swap_test::RigOptions;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

// source (1 + t) -> filter (lowpass, alpha 0.2) -> scale (gain 20, outside bounded_gain's range)
const char* const kTask = R"(<?xml version="1.0"?>
<task name="swap">
  <clock mode="free" period="0.1"/>
  <component id="source" type="demo.ramp">
    <param name="offset" value="1"/>
    <param name="slope" value="1"/>
  </component>
  <component id="filter" type="demo.lowpass">
    <param name="alpha" value="0.2"/>
  </component>
  <component id="scale" type="demo.gain">
    <param name="gain" value="20"/>
  </component>
  <connect from="source.value" to="filter.in"/>
  <connect from="filter.out" to="scale.in"/>
</task>
)";

// The demo plugin and the swap fixture (for swapfix.bounded_gain), from its build folder.
RigOptions with_fixture() {
  RigOptions o;
  o.search_paths = {agarre::hot_swap_test::fixture_variant(1).parent_path()};
  o.libraries = {agarre::hot_swap_test::demo_library(), agarre::hot_swap_test::fixture_variant(1)};
  return o;
}

double number(const ParamValue& v) { return std::get<double>(v); }

}  // namespace

TEST_CASE("a filter swapped for another type mid-run: the next cycle runs the new code", "[swap]") {
  Rig rig(kTask);
  for (int i = 0; i < 5; ++i) rig.cycle();
  const double lagging = rig.value("filter", "out");
  CHECK(lagging < rig.value("source", "value") - 0.1);  // the low-pass lags behind the ramp

  const std::string reply = rig.command("swap filter demo.gain");
  CHECK(reply == "ok: 'filter' is now demo.gain (was demo.lowpass); parameters not carried over: alpha (the "
                 "replacement has no such parameter)");
  CHECK(rig.type_of("filter") == "demo.gain");
  const auto records = rig.swap().records();
  REQUIRE(records.size() == 1);
  CHECK(records[0].ok);
  CHECK(records[0].cycle == 5);  // the first cycle that runs with it
  CHECK(records[0].request == "swap filter demo.gain");
  CHECK(records[0].source == "test");
  CHECK(records[0].result == reply);
  CHECK(records[0].latency_s >= 0.0);
  CHECK(records[0].task_time_s == Approx(0.5));

  rig.cycle();  // gain 1 (its default): the input passes as it is, and downstream reads the new output
  CHECK(rig.value("filter", "out") == rig.value("source", "value"));
  CHECK(rig.value("scale", "out") == Approx(20 * rig.value("source", "value")));

  // And back: demo.gain exports no state, so the low-pass starts from its input, with its
  // default alpha (0.5: demo.gain had no alpha to carry).
  CHECK(rig.command("swap filter demo.lowpass") ==
        "ok: 'filter' is now demo.lowpass (was demo.gain); parameters not carried over: gain (the replacement has no "
        "such parameter)");
  rig.cycle();
  const double primed = rig.value("filter", "out");
  CHECK(primed == rig.value("source", "value"));
  rig.cycle();
  CHECK(rig.value("filter", "out") == Approx(primed + 0.5 * (rig.value("source", "value") - primed)));
}

TEST_CASE("a swap carries parameters by name and the state over, and reports the values that do not fit", "[swap]") {
  Rig rig(kTask, with_fixture());
  for (int i = 0; i < 5; ++i) rig.cycle();

  // Same type: alpha (0.2) and the filter state carried, nothing to report.
  double before = rig.value("filter", "out");
  CHECK(rig.command("swap filter demo.lowpass") == "ok: 'filter' is now demo.lowpass (was demo.lowpass)");
  rig.cycle();
  CHECK(rig.value("filter", "out") == Approx(before + 0.2 * (rig.value("source", "value") - before)));
  CHECK(number(rig.component("filter")->parameter("alpha")) == 0.2);

  // Another type that has an alpha: carried; its gain keeps its default.
  CHECK(rig.command("swap filter swapfix.bounded_gain") == "ok: 'filter' is now swapfix.bounded_gain (was demo.lowpass)");
  CHECK(number(rig.component("filter")->parameter("alpha")) == 0.2);
  rig.cycle();
  CHECK(rig.value("filter", "out") == rig.value("source", "value"));

  // gain 20 does not fit bounded_gain's 0..10: reported with the reason, the default stays.
  const std::string reply = rig.command("swap scale swapfix.bounded_gain");
  CHECK_THAT(reply, StartsWith("ok: 'scale' is now swapfix.bounded_gain (was demo.gain); parameters not carried over: gain ("));
  CHECK_THAT(reply, Contains("10"));
  CHECK(number(rig.component("scale")->parameter("gain")) == 1.0);
  rig.cycle();
  CHECK(rig.value("scale", "out") == rig.value("filter", "out"));
}

TEST_CASE("a replacement with other interfaces is refused and the old instance keeps running", "[swap]") {
  Rig rig(kTask);
  for (int i = 0; i < 3; ++i) rig.cycle();
  const Component* old = rig.component("scale");

  const std::string reply = rig.command("swap scale demo.image_source");
  CHECK_THAT(reply, StartsWith("error: 'scale' keeps running as demo.gain: the replacement's interfaces differ: "));
  CHECK_THAT(reply, Contains("input 'in' is missing"));
  CHECK_THAT(reply, Contains("output 'out' is missing"));
  CHECK_THAT(reply, Contains("output 'image' is not declared"));
  CHECK(rig.component("scale") == old);
  CHECK(rig.type_of("scale") == "demo.gain");
  rig.cycle();
  CHECK(rig.value("scale", "out") == Approx(20 * rig.value("filter", "out")));

  const auto records = rig.swap().records();
  REQUIRE(records.size() == 1);
  CHECK_FALSE(records[0].ok);
  CHECK(records[0].result == reply);
}

TEST_CASE("unknown types, unknown components, bad parameters and bad commands are refused, nothing changed", "[swap]") {
  Rig rig(kTask);
  for (int i = 0; i < 3; ++i) rig.cycle();
  const Component* source = rig.component("source");
  const Component* filter = rig.component("filter");
  const Component* scale = rig.component("scale");

  CHECK(rig.command("swap filter demo.nope") == "error: unknown component type 'demo.nope'");
  CHECK(rig.command("swap nope demo.gain") == "error: no component 'nope' in the task (components: source, filter, scale)");
  CHECK(rig.command("set nope alpha 0.5") == "error: no component 'nope' in the task (components: source, filter, scale)");
  CHECK(rig.command("set filter nope 0.5") == "error: 'filter' (demo.lowpass) has no parameter 'nope'");
  const std::string range = rig.command("set filter alpha 5");
  CHECK_THAT(range, StartsWith("error: parameter 'alpha' of 'filter': "));
  CHECK_THAT(range, Contains("1"));  // the range's bound
  CHECK_THAT(rig.command("set scale gain lots"), StartsWith("error: parameter 'gain' of 'scale': "));
  CHECK(rig.command("swap filter") == "error: usage: swap <component> <type>");
  CHECK(rig.command("set filter alpha") == "error: usage: set <component> <param> <value>");
  CHECK(rig.command("reload") == "error: usage: reload <library file, file name or type>");
  CHECK_THAT(rig.command("frobnicate now"), StartsWith("error: unknown command 'frobnicate'; commands: swap"));
  CHECK(rig.command("apply") == "error: the task was not loaded from a file");

  CHECK(rig.component("source") == source);
  CHECK(rig.component("filter") == filter);
  CHECK(rig.component("scale") == scale);
  CHECK(number(filter->parameter("alpha")) == 0.2);
  CHECK(number(scale->parameter("gain")) == 20.0);
  const double before = rig.value("filter", "out");
  rig.cycle();
  CHECK(rig.value("filter", "out") == Approx(before + 0.2 * (rig.value("source", "value") - before)));

  const auto records = rig.swap().records();
  CHECK(records.size() == 11);
  for (const auto& r : records) CHECK_FALSE(r.ok);
}

TEST_CASE("set takes effect at the next cycle with the other parameters and the state carried", "[set]") {
  Rig rig(kTask);
  for (int i = 0; i < 4; ++i) rig.cycle();
  const Component* old_scale = rig.component("scale");

  CHECK(rig.command("set scale gain 3") == "ok: scale.gain = 3");
  CHECK(rig.component("scale") != old_scale);  // a new instance of the same type
  rig.cycle();
  CHECK(rig.value("scale", "out") == Approx(3 * rig.value("filter", "out")));

  // The ramp's offset (1) is carried while its slope changes: 1 + 2 t.
  CHECK(rig.command("set source slope 2") == "ok: source.slope = 2");
  rig.cycle();
  CHECK(rig.value("source", "value") == Approx(1 + 2 * (rig.time_s() - 0.1)));

  // State hand-over: the new low-pass goes on from the old one's state with the new alpha
  // (a fresh one would start from its input).
  const double state = rig.value("filter", "out");
  CHECK(rig.command("set filter alpha 0.25") == "ok: filter.alpha = 0.25");
  rig.cycle();
  const double in = rig.value("source", "value");
  CHECK(rig.value("filter", "out") == Approx(state + 0.25 * (in - state)));
  CHECK(rig.value("filter", "out") != Approx(in));
}

TEST_CASE("status, help and log answer without being logged as swaps, stop asks the run to end", "[commands]") {
  Rig rig(kTask);
  rig.cycle();
  CHECK(rig.command("set scale gain 4") == "ok: scale.gain = 4");
  const std::string status = rig.command("status");
  CHECK_THAT(status, StartsWith("ok: cycle 1; 3 components:"));
  CHECK_THAT(status, Contains("filter=demo.lowpass (agarre_demo.so)"));
  CHECK_THAT(rig.command("help"), StartsWith("ok: commands: swap <component> <type>"));
  CHECK(rig.command("log") == "ok: cycle 1 set scale gain 4 -> ok: scale.gain = 4");
  CHECK(rig.swap().records().size() == 1);
  // Several entries: one reply line on the socket, one printed line each.
  rig.cycle();
  CHECK(rig.command("set scale gain 5") == "ok: scale.gain = 5");
  const std::string log = rig.command("log");
  CHECK(log == "ok: cycle 1 set scale gain 4 -> ok: scale.gain = 4\tcycle 2 set scale gain 5 -> ok: scale.gain = 5");
  CHECK(reply_as_lines(log) == "ok: cycle 1 set scale gain 4 -> ok: scale.gain = 4\n  cycle 2 set scale gain 5 -> ok: scale.gain = 5");

  // run() ends after the cycle in which stop was applied.
  rig.task().settings().cycles = 1000;
  rig.executor().stop();
  int cycles_run = 0;
  const RunResult r = rig.executor().run([&](const CycleReport&) {
    if (++cycles_run == 10) (void)rig.swap().submit("stop", "test");
    rig.swap().apply_pending();
  });
  CHECK(r.stop_reason == "stop requested on the control channel");
  CHECK(cycles_run == 10);
  CHECK(rig.swap().records().back().request == "stop");
}

TEST_CASE("a safety component refuses swap and set while the task runs, unless the run allows it", "[swap][safety]") {
  const std::string task = R"(<task name="safe"><clock mode="free" period="0.1"/>
    <component id="source" type="demo.ramp"><param name="slope" value="10"/></component>
    <component id="limit" type="demo.limit"><param name="limit" value="2"/></component>
    <connect from="source.value" to="limit.in"/>
  </task>)";
  Rig rig(task);
  for (int i = 0; i < 3; ++i) rig.cycle();
  const Component* limit = rig.component("limit");
  const std::string refusal =
      "error: 'limit' (demo.limit) is a safety component and refuses live changes: it bounds the value sent on; a live "
      "change could loosen the bound; stop the task to change it (or run with --allow-safety-changes, for development)";
  CHECK(rig.command("set limit limit 100") == refusal);
  CHECK(rig.command("swap limit demo.gain") == refusal);
  CHECK(rig.component("limit") == limit);
  rig.cycle();
  CHECK(rig.value("limit", "out") <= 2.0);
  CHECK(rig.command("set source slope 20") == "ok: source.slope = 20");  // the others still change

  RigOptions allowed;
  allowed.allow_safety_changes = true;
  Rig dev(task, allowed);
  dev.cycle();
  CHECK(dev.command("set limit limit 100") == "ok: limit.limit = 100");
}
