// The scene file: defaults, every element read, and errors that name the file and line.
#include <catch2/catch.hpp>

#include <algorithm>

#include "agarre/sim/scene.hpp"

using namespace agarre::sim;

namespace {

const std::filesystem::path kData = AGARRE_SIM_SCENE_TEST_DATA;

SceneLoad parse(const std::string& text) { return parse_scene(text, "scene.xml", kData); }

bool has_error(const SceneLoad& load, const std::string& fragment) {
  return std::any_of(load.errors.begin(), load.errors.end(),
                     [&](const std::string& e) { return e.find(fragment) != std::string::npos; });
}

std::string all(const SceneLoad& load) {
  std::string out;
  for (const auto& e : load.errors) out += e + "\n";
  return out;
}

}  // namespace

TEST_CASE("a minimal scene takes the documented defaults") {
  const auto load = parse(R"(<scene version="1"><object file="some_object.xml"/></scene>)");
  INFO(all(load));
  REQUIRE(load.ok());
  const Scene& s = *load.scene;
  CHECK(s.seed == 1);
  CHECK(s.physics.time_step_s == Approx(0.004));
  CHECK(s.robot.mode == SceneRobotMode::arm);
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].file == (kData / "some_object.xml").lexically_normal());
  CHECK_FALSE(s.variation.any());
}

TEST_CASE("every element of a full scene is read") {
  const auto load = parse(R"(<?xml version="1.0"?>
<scene version="1" name="full" seed="42">
  <physics time_step_s="0.002" solver_iterations="150" gravity_mps2="9.8"/>
  <table size_x_m="1.0" size_y_m="0.8" friction="0.7" grey="0.2" texture="checker" texture_contrast="0.4" texture_scale_m="0.05"/>
  <light direction="0 0 2" intensity="0.9" ambient="0.2"/>
  <robot mode="floating" start_tcp_m="0.4 0.1 0.3" start_yaw_rad="0.5"/>
  <gripper start_opening_m="0.08" max_force_n="5" finger_friction="1.1"/>
  <stereo_head backend="osmesa" render_threads="1" noise_sigma="2" blur_sigma_px="0.5" exposure="1.2" depth="true"/>
  <object file="some_object.xml" name="target" x_m="0.4" y_m="0.05" yaw_rad="0.3" friction="0.6" mass_kg="0.05" grey="0.9"/>
  <variation position_m="0.02" yaw_rad="0.5" distractors="1 3" light_intensity="-0.2 0.2" friction_scale="0.5 1.5">
    <distractor file="some_object.xml"/>
  </variation>
</scene>)");
  INFO(all(load));
  REQUIRE(load.ok());
  const Scene& s = *load.scene;
  CHECK(s.name == "full");
  CHECK(s.seed == 42);
  CHECK(s.physics.solver_iterations == 150);
  CHECK(s.table.texture == TableTexture::checker);
  CHECK(s.light.direction.isApprox(Eigen::Vector3d::UnitZ()));
  CHECK(s.robot.mode == SceneRobotMode::floating);
  CHECK(s.robot.start_tcp_m.isApprox(Eigen::Vector3d(0.4, 0.1, 0.3)));
  CHECK(s.gripper.max_force_n == 5.0);
  CHECK(s.stereo_head.backend == "osmesa");
  CHECK(s.stereo_head.depth);
  REQUIRE(s.objects.size() == 1);
  CHECK(s.objects[0].name == "target");
  CHECK(*s.objects[0].friction == 0.6);
  CHECK(*s.objects[0].mass_kg == 0.05);
  CHECK(s.variation.distractors_min == 1);
  CHECK(s.variation.distractors_max == 3);
  CHECK(s.variation.distractor_files.size() == 1);
  CHECK(s.variation.friction_scale == Eigen::Vector2d(0.5, 1.5));
}

TEST_CASE("scene errors name the file and line and every problem is reported at once") {
  const auto load = parse(R"(<scene version="1">
  <tabel/>
  <physics time_step_s="fast" solver_iteration="3"/>
  <light direction="0 0"/>
  <robot mode="flying" start_tcp_m="0.4 0 -0.1"/>
  <object file="missing.xml" x_m="3"/>
  <object/>
</scene>)");
  REQUIRE_FALSE(load.ok());
  INFO(all(load));
  CHECK(has_error(load, "scene.xml:2: error: unknown element <tabel> in <scene>"));
  CHECK(has_error(load, "did you mean 'table'?"));
  CHECK(has_error(load, "scene.xml:3: error: <physics> time_step_s is 'fast', expected a number"));
  CHECK(has_error(load, "scene.xml:3: error: <physics> has an unknown attribute 'solver_iteration'"));
  CHECK(has_error(load, "did you mean 'solver_iterations'?"));
  CHECK(has_error(load, "scene.xml:4: error: <light> direction has 2 numbers, expected 3"));
  CHECK(has_error(load, "scene.xml:5: error: <robot> mode is 'flying', expected one of arm, floating"));
  CHECK(has_error(load, "scene.xml:5: error: <robot> start_tcp_m has z = -0.1"));
  CHECK(has_error(load, "scene.xml:6: error: <object> file 'missing.xml' is not a file"));
  CHECK(has_error(load, "scene.xml:6: error: <object> at (3"));
  CHECK(has_error(load, "scene.xml:7: error: <object> is missing file"));
}

TEST_CASE("malformed scene text, a wrong root, ranges and a missing file are reported") {
  CHECK(has_error(parse("<scene><object file='some_object.xml'>"), "scene.xml:1: error: malformed XML"));
  CHECK(has_error(parse("<task/>"), "the root element is <task>, expected <scene>"));
  CHECK(has_error(parse("<scene/>"), "has no <object>"));
  CHECK(has_error(parse(R"(<scene><physics time_step_s="0.5"/><object file="some_object.xml"/></scene>)"),
                  "expected a value between 1e-05 and 0.02"));
  CHECK(has_error(parse(R"(<scene version="2"><object file="some_object.xml"/></scene>)"), "version 2 is not known"));
  CHECK(has_error(parse(R"(<scene><variation distractors="2"/><object file="some_object.xml"/></scene>)"),
                  "has no <distractor"));
  CHECK(has_error(parse(R"(<scene><variation light_intensity="0.5 0.1"/><object file="some_object.xml"/></scene>)"),
                  "the low end exceeds the high end"));
  const auto missing = load_scene_file(kData / "no_such_scene.xml");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.errors.front().find("no_such_scene.xml: error: cannot read the scene file") != std::string::npos);
}
