// The landmark file: exact round trip, and errors that name the file, the line and the field.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "agarre/control/landmark_file.hpp"
#include "target_scene.hpp"

using namespace agarre::control;
using Catch::Matchers::Contains;

namespace {

std::string only_error(const LandmarkRead& r) {
  REQUIRE_FALSE(r.ok());
  REQUIRE(r.errors.size() == 1);
  return r.errors.front();
}

const char* kGood = R"(<?xml version="1.0"?>
<landmark version="1" finger_border="bottom">
  <camera name="left" p1_u_px="352.5" p1_v_px="439.5" p2_u_px="486" p2_v_px="439.5"/>
  <camera name="right" p1_u_px="152.5" p1_v_px="439.5" p2_u_px="286" p2_v_px="439.5"/>
</landmark>
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("a landmark file reads back exactly what was written") {
  LandmarkImage landmark = testing::scene_landmark();
  landmark.finger_border = ImageBorder::left;
  landmark.left[0].u_px = 0.1 + 0.2;  // not a short decimal
  const LandmarkRead r = parse_landmark(format_landmark(landmark), "mem.xml");
  REQUIRE(r.ok());
  CHECK(*r.landmark == landmark);

  const std::filesystem::path dir = CONTROL_TARGET_SCRATCH_DIR;
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "landmark.xml";
  REQUIRE(write_landmark_file(landmark, file));
  const LandmarkRead back = read_landmark_file(file);
  REQUIRE(back.ok());
  CHECK(*back.landmark == landmark);
}

TEST_CASE("the documented example reads") {
  const LandmarkRead r = parse_landmark(kGood, "good.xml");
  REQUIRE(r.ok());
  CHECK(r.landmark->left[1].u_px == 486.0);
  CHECK(r.landmark->finger_border == ImageBorder::bottom);
}

TEST_CASE("errors name the file, the line and the field") {
  CHECK(only_error(parse_landmark(replaced(kGood, R"( p2_v_px="439.5"/>
  <camera name="right")", R"(/>
  <camera name="right")"),
                                  "a.xml")) == "a.xml:3: <camera name=\"left\"> has no p2_v_px attribute");
  CHECK(only_error(parse_landmark(replaced(kGood, "p1_u_px=\"152.5\"", "p1_u_px=\"15x\""), "b.xml")) ==
        "b.xml:4: <camera name=\"right\"> p1_u_px=\"15x\" is not a finite number");
  CHECK(only_error(parse_landmark(replaced(kGood, "\"bottom\"", "\"down\""), "c.xml")) ==
        "c.xml:2: <landmark> finger_border=\"down\" is not top, bottom, left or right");
  const LandmarkRead twice = parse_landmark(replaced(kGood, "name=\"right\"", "name=\"left\""), "d.xml");
  REQUIRE(twice.errors.size() == 2);
  CHECK(twice.errors[0] == "d.xml:4: a second <camera name=\"left\">");
  CHECK(twice.errors[1] == "d.xml:2: <landmark> has no <camera name=\"right\">");
  CHECK(only_error(parse_landmark(replaced(kGood, "version=\"1\"", "version=\"2\""), "e.xml")) ==
        "e.xml:2: <landmark> version is \"2\", expected \"1\"");
  const LandmarkRead unknown = parse_landmark(replaced(kGood, "<camera name=\"left\"", "<cam name=\"left\""), "f.xml");
  REQUIRE(unknown.errors.size() == 2);
  CHECK(unknown.errors[0] == "f.xml:3: unknown element <cam> in <landmark>, expected <camera>");
  CHECK(unknown.errors[1] == "f.xml:2: <landmark> has no <camera name=\"left\">");
  CHECK_THAT(only_error(parse_landmark("<landmark version=\"1\"", "g.xml")), Contains("g.xml:1: not a readable XML document"));
  CHECK(only_error(parse_landmark("<stereo_head/>", "h.xml")) == "h.xml:1: the root element is <stereo_head>, expected <landmark>");
  CHECK(only_error(read_landmark_file("/nonexistent/landmark.xml")) == "/nonexistent/landmark.xml: cannot open the landmark file");
}

TEST_CASE("a missing camera and a missing border are both reported") {
  const LandmarkRead r = parse_landmark("<landmark version=\"1\">\n  <camera name=\"left\" p1_u_px=\"1\" p1_v_px=\"2\" "
                                        "p2_u_px=\"3\" p2_v_px=\"4\"/>\n</landmark>",
                                        "i.xml");
  REQUIRE(r.errors.size() == 2);
  CHECK(r.errors[0] == "i.xml:1: <landmark> has no finger_border attribute (top, bottom, left or right)");
  CHECK(r.errors[1] == "i.xml:1: <landmark> has no <camera name=\"right\">");
}
