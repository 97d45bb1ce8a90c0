// Task variants as data (docs/task-xml.md#extends-and-set): a task extends another and changes
// parameters, component types and behavior files by path, in that use only.
#include <catch2/catch.hpp>

#include "agarre/host/xml_loader.hpp"
#include "test_support.hpp"

using namespace agarre;
using namespace agarre::test;

namespace {
double param_of(const Loaded& l, const std::string& path, const std::string& name) {
  const auto i = l.task->find(path);
  REQUIRE(i < l.task->nodes().size());
  return std::get<double>(l.task->nodes()[i].component->parameter(name));
}
std::string type_of(const Loaded& l, const std::string& path) {
  const auto i = l.task->find(path);
  REQUIRE(i < l.task->nodes().size());
  return l.task->nodes()[i].type;
}

// base.xml: a ramp through two uses of one behavior (a low-pass, then a gain) into a sum.
std::string make_base(const std::string& dir) {
  write_file(dir + "/behaviors/smoother.xml", R"(<behavior name="smoother">
  <input name="in" to="smooth.in"/>
  <output name="out" from="scale.out"/>
  <param name="alpha" to="smooth.alpha" default="0.2"/>
  <param name="gain" to="scale.gain"/>
  <component id="smooth" type="demo.lowpass"/>
  <component id="scale" type="demo.gain"><param name="gain" value="2"/></component>
  <connect from="smooth.out" to="scale.in"/>
</behavior>)");
  write_file(dir + "/behaviors/scaler.xml", R"(<behavior name="scaler">
  <input name="in" to="scale.in"/>
  <output name="out" from="scale.out"/>
  <param name="alpha" to="scale.gain"/>
  <param name="gain" to="scale.gain"/>
  <component id="scale" type="demo.gain"/>
</behavior>)");
  write_file(dir + "/behaviors/stage.xml", R"(<behavior name="stage">
  <input name="in" to="stage.in"/>
  <output name="out" from="stage.out"/>
  <component id="stage" type="demo.gain"/>
</behavior>)");
  return write_file(dir + "/base.xml", R"(<task name="base">
  <clock mode="free"/>
  <run cycles="5"/>
  <component id="src" type="demo.ramp"/>
  <behavior id="a" file="behaviors/smoother.xml"><param name="alpha" value="0.3"/></behavior>
  <behavior id="b" file="behaviors/smoother.xml"/>
  <component id="sum" type="demo.sum"/>
  <connect from="src.value" to="a.in"/>
  <connect from="src.value" to="b.in"/>
  <connect from="a.out" to="sum.a"/>
  <connect from="b.out" to="sum.b"/>
  <behavior id="c" file="behaviors/stage.xml"/>
  <behavior id="d" file="behaviors/stage.xml"/>
  <component id="log" type="demo.console"/>
  <connect from="sum.out" to="c.in"/>
  <connect from="c.out" to="d.in"/>
  <connect from="d.out" to="log.value"/>
</task>)");
}
}  // namespace

TEST_CASE("a task that extends another is the base with its <set> lines applied", "[variants]") {
  const auto dir = scratch_dir("variants_extend");
  make_base(dir);
  const auto variant = write_file(dir + "/variants/fast.xml", R"(<task extends="../base.xml" doc="faster, scaled">
  <run cycles="7"/>
  <set param="a.alpha" value="0.9"/>
  <set param="b/scale.gain" value="4"/>
  <set component="c/stage" type="demo.limit"/>
</task>)");
  auto l = load_file(variant);
  INFO(l.errors());
  REQUIRE(l.task);
  CHECK(l.task->settings().name == "fast");  // its own name: ${out} is out/fast
  CHECK(l.task->settings().cycles == 7u);
  CHECK(param_of(l, "a/smooth", "alpha") == 0.9);  // over the includer's 0.3
  CHECK(param_of(l, "b/scale", "gain") == 4.0);
  CHECK(type_of(l, "c/stage") == "demo.limit");
  CHECK(type_of(l, "d/stage") == "demo.gain");  // the other use of the file is untouched
}

TEST_CASE("a <set> chooses a behavior file; the includer's values stay; --set still wins", "[variants]") {
  const auto dir = scratch_dir("variants_file");
  make_base(dir);
  const auto variant = write_file(dir + "/scaled.xml", R"(<task extends="base.xml">
  <set behavior="a" file="behaviors/scaler.xml"/>
  <set param="b.gain" value="3"/>
</task>)");
  {
    auto l = load_file(variant);
    INFO(l.errors());
    REQUIRE(l.task);
    CHECK(l.task->find("a/smooth") == l.task->nodes().size());
    CHECK(param_of(l, "a/scale", "gain") == 0.3);  // base's <param name="alpha" value="0.3"/> on the new file
    CHECK(param_of(l, "b/scale", "gain") == 3.0);
  }
  auto l = load_file(variant, {{"b.gain", "6"}});
  REQUIRE(l.task);
  CHECK(param_of(l, "b/scale", "gain") == 6.0);
}

TEST_CASE("extends chains: a variant of a variant, each <set> in order, base first", "[variants]") {
  const auto dir = scratch_dir("variants_chain");
  make_base(dir);
  write_file(dir + "/one.xml", R"(<task extends="base.xml"><set param="b.gain" value="3"/><set param="a.gain" value="5"/></task>)");
  const auto two = write_file(dir + "/two.xml", R"(<task extends="one.xml" name="two"><set param="b.gain" value="8"/></task>)");
  auto l = load_file(two);
  INFO(l.errors());
  REQUIRE(l.task);
  CHECK(param_of(l, "b/scale", "gain") == 8.0);
  CHECK(param_of(l, "a/scale", "gain") == 5.0);
  Diagnostics diags;
  const TaskDef def = load_task_file(two, diags);
  CHECK(def.extends == std::vector<std::string>{dir + "/one.xml", dir + "/base.xml"});
}

TEST_CASE("an extending task may add components and connections, not reuse an id", "[variants]") {
  const auto dir = scratch_dir("variants_add");
  make_base(dir);
  const auto variant = write_file(dir + "/more.xml", R"(<task extends="base.xml">
  <component id="probe" type="demo.console"/>
  <connect from="sum.out" to="probe.value"/>
  <component id="sum" type="demo.sum"/>
</task>)");
  auto l = load_file(variant);
  CHECK_FALSE(l.task);
  CHECK_THAT(l.errors(), Catch::Contains(variant + ":4: error: duplicate id 'sum' (first used at " + dir + "/base.xml:7)"));
}

TEST_CASE("a <set> on the sequencer sets the machine's parameter and a state's timeout", "[variants]") {
  // The demo plugins have no sequencer: the syntax is checked here, the binding by the mission
  // task files (tasks/grasp_mission_*.xml in the task-file test).
  Diagnostics diags;
  const TaskDef def = load_task_text(R"(<task>
  <component id="src" type="demo.ramp"/>
  <sequencer name="machine" type="x.y"><param name="retries" value="1"/><state name="wait" timeout_s="5"/></sequencer>
  <set param="machine.retries" value="3"/>
  <set param="machine.speed" value="2"/>
  <set state="wait" timeout_s="60"/>
</task>)", "inline.xml", diags);
  CHECK_FALSE(diags.has_errors());
  REQUIRE(def.sequencer);
  REQUIRE(def.sequencer->states.size() == 1);
  CHECK(def.sequencer->states[0].timeout_s == 60.0);
  REQUIRE(def.sequencer->params.size() == 2);
  CHECK(def.sequencer->params[0].value == "3");
  CHECK(def.sequencer->params[0].where.line == 4);
  CHECK(def.sequencer->params[1].name == "speed");
  CHECK(def.param_sets.empty());
}

TEST_CASE("a behavior file validates as a task of that one behavior, its inputs open", "[variants]") {
  const auto dir = scratch_dir("variants_behavior");
  make_base(dir);
  Diagnostics diags;
  const TaskDef def = load_task_or_behavior_file(dir + "/behaviors/smoother.xml", diags);
  CHECK_FALSE(diags.has_errors());
  CHECK(def.open_inputs);
  REQUIRE(def.composites.size() == 1);
  REQUIRE(def.composites[0].def);
  CHECK(def.composites[0].def->name == "smoother");
}
