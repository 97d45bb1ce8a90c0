// What the sim plugin refuses, and how it says so: a component naming a world the task does not
// have, a task with no world at all, two worlds with one name, a scene file with errors (its
// file:line messages in the refusal), a stereo head on a world built without a renderer.
#include <catch2/catch.hpp>

#include "test_support.hpp"

namespace agarre::sim::test {
namespace {

const std::string kFloatingScene = AGARRE_SIM_DIR_FOR_TESTS "/scenes/floating.xml";

// The task's start() refusal ("" when it starts).
std::string start_refusal(agarre::test::Loaded& loaded) {
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  Executor executor(*loaded.task);
  const Status st = executor.start();
  if (st) executor.stop();
  return st ? std::string() : st.message;
}

}  // namespace

TEST_CASE("a sim component naming a missing world is refused at start, naming the worlds there are", "[refusal]") {
  auto loaded = agarre::test::load_text(R"(<task name="t">
  <clock mode="lockstep" source="sim" period="0.04"/>
  <component id="sim" type="sim.world">
    <param name="scene" value=")" + kFloatingScene + R"("/><param name="render" value="false"/>
  </component>
  <component id="arm" type="sim.arm"><param name="world" value="elsewhere"/></component>
</task>)");
  const std::string why = start_refusal(loaded);
  CHECK_THAT(why, Catch::Contains("parameter 'world': no sim.world named 'elsewhere' in this task") &&
                      Catch::Contains("known: 'sim'"));
}

TEST_CASE("a sim component in a task without any sim.world is refused, saying what to add", "[refusal]") {
  auto loaded = agarre::test::load_text(R"(<task name="t">
  <clock mode="free" period="0.04"/>
  <component id="contacts" type="sim.finger_contacts"/>
</task>)");
  const std::string why = start_refusal(loaded);
  CHECK_THAT(why, Catch::Contains("there is no sim.world at all") && Catch::Contains("type=\"sim.world\""));
}

TEST_CASE("two sim.world components with one name are refused", "[refusal]") {
  auto loaded = agarre::test::load_text(R"(<task name="t">
  <clock mode="lockstep" source="a" period="0.04"/>
  <component id="a" type="sim.world">
    <param name="scene" value=")" + kFloatingScene + R"("/><param name="render" value="false"/>
  </component>
  <component id="b" type="sim.world">
    <param name="scene" value=")" + kFloatingScene + R"("/><param name="render" value="false"/>
  </component>
</task>)");
  CHECK_FALSE(loaded.task);
  CHECK_THAT(loaded.errors(), Catch::Contains("a sim.world named 'sim' exists already"));
}

TEST_CASE("a scene file with errors is refused with its file:line messages", "[refusal]") {
  const std::string dir = agarre::test::scratch_dir("sim_components_bad_scene");
  const std::string scene = agarre::test::write_file(dir + "/bad.xml", R"(<?xml version="1.0"?>
<scene version="1" name="bad" seed="1">
  <robot mode="flying"/>
  <object file="missing.xml"/>
</scene>
)");
  auto loaded = agarre::test::load_text(R"(<task name="t">
  <clock mode="lockstep" source="sim" period="0.04"/>
  <component id="sim" type="sim.world"><param name="scene" value=")" + scene + R"("/></component>
</task>)");
  CHECK_FALSE(loaded.task);
  const std::string errors = loaded.errors();
  INFO(errors);
  CHECK_THAT(errors, Catch::Contains("component 'sim' (sim.world) refused its configuration"));
  CHECK_THAT(errors, Catch::Contains(scene + ":3: error:") && Catch::Contains("flying"));
  CHECK_THAT(errors, Catch::Contains(scene + ":4: error:") && Catch::Contains("missing.xml"));
}

TEST_CASE("a stereo head on a world built without a renderer is refused", "[refusal]") {
  auto loaded = agarre::test::load_text(R"(<task name="t">
  <clock mode="lockstep" source="sim" period="0.04"/>
  <component id="sim" type="sim.world">
    <param name="scene" value=")" + kFloatingScene + R"("/><param name="render" value="false"/>
  </component>
  <component id="head" type="sim.stereo_head"/>
</task>)");
  CHECK_THAT(start_refusal(loaded), Catch::Contains("render=false"));
}

}  // namespace agarre::sim::test
