// Task variants as data (docs/task-xml.md#extends-and-set): a task extends another and changes
// parameters, component types and behavior files by path, in that use only.
#include <catch2/catch.hpp>

#include "agarre/host/xml_loader.hpp"
#include "test_support.hpp"

using namespace agarre;
using namespace agarre::test;

namespace {
std::string type_of(const Loaded& l, const std::string& path) {
  const auto i = l.task->find(path);
  REQUIRE(i < l.task->nodes().size());
  return l.task->nodes()[i].type;
}

// base.xml: a ramp through two uses of a behavior (a low-pass, then a gain) into a sum, then
// through two uses of another (one gain whose type is a parameter) into a console.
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
  write_file(dir + "/behaviors/stage.xml", R"(<behavior name="stage">
  <input name="in" to="stage.in"/>
  <output name="out" from="stage.out"/>
  <param name="stage_type" type_of="stage"/>
  <component id="stage" type="demo.gain"/>
</behavior>)");
  // a and b: two uses of one file; c and d: two of another, in series.
  return write_file(dir + "/base.xml", R"(<task name="base">
  <run cycles="5"/>
  <component id="src" type="demo.ramp"/>
  <behavior id="a" file="behaviors/smoother.xml"><param name="alpha" value="0.3"/></behavior>
  <behavior id="b" file="behaviors/smoother.xml"/>
  <behavior id="c" file="behaviors/stage.xml"/>
  <behavior id="d" file="behaviors/stage.xml"/>
  <component id="sum" type="demo.sum"/>
  <component id="log" type="demo.console"/>
  <connect from="src.value" to="a.in"/> <connect from="src.value" to="b.in"/>
  <connect from="a.out" to="sum.a"/> <connect from="b.out" to="sum.b"/>
  <connect from="sum.out" to="c.in"/> <connect from="c.out" to="d.in"/> <connect from="d.out" to="log.value"/>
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
  CHECK(double_parameter(l, "a/smooth", "alpha") == 0.9);  // over the includer's 0.3
  CHECK(double_parameter(l, "b/scale", "gain") == 4.0);
  CHECK(type_of(l, "c/stage") == "demo.limit");
  CHECK(type_of(l, "d/stage") == "demo.gain");  // the other use of the file is untouched
}

TEST_CASE("a <set> chooses a behavior file; the includer's values stay; --set still wins", "[variants]") {
  const auto dir = scratch_dir("variants_file");
  make_base(dir);
  const auto variant = write_file(dir + "/staged.xml", R"(<task extends="base.xml">
  <set behavior="b" file="behaviors/stage.xml"/>
  <set param="a.gain" value="3"/>
</task>)");
  {
    auto l = load_file(variant);
    INFO(l.errors());
    REQUIRE(l.task);
    CHECK(l.task->find("b/smooth") == l.task->nodes().size());
    CHECK(type_of(l, "b/stage") == "demo.gain");
    CHECK(double_parameter(l, "a/scale", "gain") == 3.0);
    auto set = load_file(variant, {{"a.gain", "6"}});
    REQUIRE(set.task);
    CHECK(double_parameter(set, "a/scale", "gain") == 6.0);
  }
  // The base gives a's alpha: a file in a's place must export it.
  const auto lacking = write_file(dir + "/lacking.xml", R"(<task extends="base.xml"><set behavior="a" file="behaviors/stage.xml"/></task>)");
  auto l = load_file(lacking);
  CHECK_FALSE(l.task);
  CHECK_THAT(l.errors(), Catch::Contains(dir + "/base.xml:4: error: composite 'a' (behaviors/stage.xml) has no parameter 'alpha'"));
}

TEST_CASE("extends chains: a variant of a variant, each <set> in order, base first", "[variants]") {
  const auto dir = scratch_dir("variants_chain");
  make_base(dir);
  write_file(dir + "/one.xml", R"(<task extends="base.xml"><set param="b.gain" value="3"/><set param="a.gain" value="5"/></task>)");
  const auto two = write_file(dir + "/two.xml", R"(<task extends="one.xml" name="two"><set param="b.gain" value="8"/></task>)");
  auto l = load_file(two);
  INFO(l.errors());
  REQUIRE(l.task);
  CHECK(double_parameter(l, "b/scale", "gain") == 8.0);
  CHECK(double_parameter(l, "a/scale", "gain") == 5.0);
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
  CHECK_THAT(l.errors(), Catch::Contains(variant + ":4: error: duplicate id 'sum' (first used at " + dir + "/base.xml:8)"));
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

TEST_CASE("a composite parameter may choose the type of inner components (type_of)", "[variants]") {
  const auto dir = scratch_dir("variants_type_param");
  make_base(dir);  // behaviors/stage.xml: <param name="stage_type" type_of="stage"/>
  write_file(dir + "/behaviors/outer.xml", R"(<behavior name="outer">
  <input name="in" to="inner.in"/>
  <param name="kind" type_of="inner.stage_type" default="demo.limit"/>
  <behavior id="inner" file="stage.xml"/>
</behavior>)");
  const auto variant = write_file(dir + "/variant.xml", R"(<task extends="base.xml">
  <set param="c.stage_type" value="demo.limit"/>
  <behavior id="e" file="behaviors/outer.xml"/>
  <behavior id="f" file="behaviors/stage.xml"><param name="stage_type" value="demo.limit"/></behavior>
  <connect from="d.out" to="e.in"/>
  <connect from="d.out" to="f.in"/>
</task>)");
  {
    auto l = load_file(variant);
    INFO(l.errors());
    REQUIRE(l.task);
    CHECK(type_of(l, "c/stage") == "demo.limit");  // a <set param>
    CHECK(type_of(l, "d/stage") == "demo.gain");   // no value: the declared type
    CHECK(type_of(l, "e/inner/stage") == "demo.limit");  // an outer default through an inner type parameter
    CHECK(type_of(l, "f/stage") == "demo.limit");  // the includer's value
  }
  auto l = load_file(variant, {{"e.kind", "demo.gain"}});
  INFO(l.errors());
  REQUIRE(l.task);
  CHECK(type_of(l, "e/inner/stage") == "demo.gain");  // --set wins
}
