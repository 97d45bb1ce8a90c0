// Composites (behaviors): flattening, exported ports and parameters, precedence, nesting.
#include <catch2/catch.hpp>

#include "agarre/host/flat_graph.hpp"
#include "test_support.hpp"

using namespace agarre;
using namespace agarre::test;

namespace {

// A two-level set-up: outer.xml includes inner.xml twice.
std::string make_nested(const std::string& dir) {
  write_file(dir + "/behaviors/inner.xml", R"(<composite name="inner" doc="gain then low-pass">
  <input name="in" to="g.in"/>
  <output name="out" from="lp.out"/>
  <param name="gain" to="g.gain" default="3"/>
  <param name="alpha" to="lp.alpha"/>
  <component id="g" type="demo.gain"><param name="gain" value="7"/></component>
  <component id="lp" type="demo.lowpass"/>
  <connect from="g.out" to="lp.in"/>
</composite>)");
  write_file(dir + "/behaviors/outer.xml", R"(<behavior name="outer">
  <input name="in" to="a.in b.in"/>
  <output name="left" from="a.out"/>
  <output name="right" from="b.out"/>
  <param name="gain" to="a.gain b.gain"/>
  <composite id="a" file="inner.xml"><param name="alpha" value="0.25"/></composite>
  <composite id="b" file="inner.xml"><param name="gain" value="5"/></composite>
</behavior>)");
  return write_file(dir + "/task.xml", R"(<task name="nested">
  <clock mode="free"/>
  <component id="src" type="demo.ramp"/>
  <behavior id="o" file="behaviors/outer.xml"/>
  <component id="sum" type="demo.sum"/>
  <connect from="src.value" to="o.in"/>
  <connect from="o.left" to="sum.a"/>
  <connect from="o.right" to="sum.b"/>
</task>)");
}
}  // namespace

TEST_CASE("a composite is flattened into path-named components", "[composite]") {
  const auto dir = scratch_dir("nested");
  auto l = load_file(make_nested(dir));
  INFO(l.errors());
  REQUIRE(l.task);
  std::vector<std::string> paths;
  for (const auto& n : l.task->nodes()) paths.push_back(n.path);
  CHECK(paths == std::vector<std::string>{"src", "sum", "o/a/g", "o/a/lp", "o/b/g", "o/b/lp"});
  // the exported input fans out to both inner composites
  CHECK(l.task->edges().size() == 6);
}

TEST_CASE("parameter precedence: inner value < composite default < includer < --set", "[composite]") {
  const auto dir = scratch_dir("precedence");
  const auto task = make_nested(dir);
  {
    auto l = load_file(task);
    REQUIRE(l.task);
    CHECK(double_parameter(l, "o/a/g", "gain") == 3.0);   // inner.xml default beats the inner <param> 7
    CHECK(double_parameter(l, "o/b/g", "gain") == 5.0);   // outer.xml's value beats the default
    CHECK(double_parameter(l, "o/a/lp", "alpha") == 0.25);
    CHECK(double_parameter(l, "o/b/lp", "alpha") == 0.5);  // not given anywhere: the component default
  }
  {
    auto l = load_file(task, {{"o.gain", "9"}, {"o/b/lp.alpha", "0.75"}});
    INFO(l.errors());
    REQUIRE(l.task);
    CHECK(double_parameter(l, "o/a/g", "gain") == 9.0);  // --set on the composite's exported parameter
    CHECK(double_parameter(l, "o/b/g", "gain") == 9.0);
    CHECK(double_parameter(l, "o/b/lp", "alpha") == 0.75);  // --set on an inner component directly
  }
}

TEST_CASE("the composite in behaviors/ runs as one filter in the demo task", "[composite]") {
  auto l = load_file(source_dir() + "/tasks/demo.xml");
  INFO(l.errors());
  REQUIRE(l.task);
  CHECK(l.task->find("filter/smooth") < l.task->nodes().size());
  CHECK(double_parameter(l, "filter/smooth", "alpha") == 0.1);
  CHECK(double_parameter(l, "filter/scale", "gain") == 0.5);
}

TEST_CASE("an override names an unknown path or parameter with a hint", "[composite]") {
  const auto dir = scratch_dir("override");
  auto l = load_file(make_nested(dir), {{"o/a/gg.gain", "1"}, {"o.gian", "1"}});
  CHECK_FALSE(l.task);
  CHECK_THAT(l.errors(), Catch::Contains("--set o/a/gg.gain=1: error: no component or composite named 'o/a/gg' (did you mean 'o/a/g'?)"));
  CHECK_THAT(l.errors(), Catch::Contains("--set o.gian=1: error: composite 'o' has no parameter 'gian' (did you mean 'gain'?)"));
  CHECK(std::holds_alternative<std::string>(parse_override("nodot=1")));
  CHECK(std::holds_alternative<std::string>(parse_override("a.b")));
}
