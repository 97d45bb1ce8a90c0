// Scene-file errors surface with file:line (issue 7, "Done when"): from load_scene_file for the
// scene's own mistakes, and from SimWorld::build for what only building finds (an object file
// that does not describe an object, a calibration that is not one), naming the scene's line and
// the other file's.
#include <catch2/catch.hpp>

#include "test_support.hpp"
#include "world_fixture.hpp"

namespace agarre::sim::test {
namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

}  // namespace

TEST_CASE("a scene file with errors gives one file:line message per mistake", "[errors]") {
  const std::string dir = agarre::test::scratch_dir("sim_world_scene_errors");
  const std::string file = agarre::test::write_file(dir + "/bad_scene.xml", R"(<?xml version="1.0"?>
<scene version="1" name="bad" seed="1">
  <physics time_step_s="0.5"/>
  <robot mode="floating" start_tcp_m="0.45 0 -0.1"/>
  <object file="no_such_object.xml" x_m="0.45"/>
  <object file=")" + object_file("disk_40") + R"(" x_m="9"/>
  <stereo_head msaa="3"/>
</scene>
)");
  const SceneLoad load = load_scene_file(file);
  const std::string all = joined(load.errors);
  INFO(all);
  CHECK_FALSE(load.ok());
  CHECK_THAT(all, Catch::Contains(file + ":3: error:") && Catch::Contains("time_step_s"));
  CHECK_THAT(all, Catch::Contains(file + ":4: error:") && Catch::Contains("start_tcp_m"));
  CHECK_THAT(all, Catch::Contains(file + ":5: error:") && Catch::Contains("no_such_object.xml"));
  CHECK_THAT(all, Catch::Contains(file + ":6: error:") && Catch::Contains("off the table"));
  CHECK_THAT(all, Catch::Contains(file + ":7: error:") && Catch::Contains("msaa is '3', expected one of"));
}

TEST_CASE("a broken object file is reported by SimWorld::build with both files' lines", "[errors]") {
  const std::string dir = agarre::test::scratch_dir("sim_world_object_errors");
  const std::string object = agarre::test::write_file(dir + "/broken.xml", R"(<object name="broken" thickness_m="0.01" density_kg_m3="1000" friction="0.5">
  <outline>0 0 0.05 0 0.05</outline>
</object>
)");
  const std::string file = agarre::test::write_file(dir + "/scene.xml", R"(<?xml version="1.0"?>
<scene version="1" name="broken object" seed="1">
  <robot mode="floating"/>

  <object file="broken.xml" x_m="0.45"/>
</scene>
)");
  const SceneLoad load = load_scene_file(file);
  INFO(joined(load.errors));
  REQUIRE(load.ok());  // the scene itself is well formed; its object is not
  const SimWorld::Built built = SimWorld::build(*load.scene, /*render=*/false);
  INFO(built.error);
  CHECK_FALSE(built.world);
  CHECK_THAT(built.error, Catch::StartsWith(file + ":5: error: the object file cannot be used"));
  CHECK_THAT(built.error, Catch::Contains(object + ":2"));
}

TEST_CASE("a calibration file that is not one is reported by SimWorld::build", "[errors]") {
  const std::string dir = agarre::test::scratch_dir("sim_world_calibration_errors");
  const std::string calibration = agarre::test::write_file(dir + "/head.xml", "<stereo_head version=\"1\">\n</stereo_head>\n");
  const std::string file = agarre::test::write_file(dir + "/scene.xml", R"(<?xml version="1.0"?>
<scene version="1" name="bad calibration" seed="1">
  <robot mode="floating"/>
  <stereo_head calibration="head.xml"/>
  <object file=")" + object_file("disk_40") + R"(" x_m="0.45"/>
</scene>
)");
  const SceneLoad load = load_scene_file(file);
  INFO(joined(load.errors));
  REQUIRE(load.ok());
  const SimWorld::Built built = SimWorld::build(*load.scene, /*render=*/false);
  INFO(built.error);
  CHECK_FALSE(built.world);
  CHECK_THAT(built.error, Catch::StartsWith(file + ": <stereo_head> calibration:"));
  CHECK_THAT(built.error, Catch::Contains("head.xml"));
}

}  // namespace agarre::sim::test
