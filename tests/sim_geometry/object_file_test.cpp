// Object files (sim/geometry/object_file): the two forms, and file:line errors for bad files.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/sim/object_file.hpp"
#include "agarre/sim/polygon_ops.hpp"

using namespace agarre::sim;
namespace fs = std::filesystem;

namespace {

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(SIM_GEOMETRY_SCRATCH_DIR) / "object_files";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

// The errors of loading `text`, which must fail.
std::vector<std::string> errors_of(const std::string& text) {
  const fs::path file = write_file("bad.xml", text);
  const ObjectLoad load = load_object_file(file);
  CHECK_FALSE(load.model.has_value());
  CHECK_FALSE(load.errors.empty());
  for (const std::string& e : load.errors) CHECK(e.rfind(file.string() + ":", 0) == 0);
  return load.errors;
}

bool has_error(const std::vector<std::string>& errors, const std::string& text) {
  for (const std::string& e : errors) {
    if (e.find(text) != std::string::npos) return true;
  }
  return false;
}

const char* kFloppy = R"(<object name="floppy" description="a plate with a hole" thickness_m="0.003" density_kg_m3="1200" friction="0.8">
  <outline>0 0  0.09 0  0.09 0.094  0 0.094</outline>
  <hole>0.02 0.07, 0.02 0.08, 0.05 0.08, 0.05 0.07</hole>
</object>
)";

}  // namespace

TEST_CASE("an outline object file loads, centred on its area centroid") {
  const ObjectLoad load = load_object_file(write_file("floppy.xml", kFloppy));
  INFO((load.errors.empty() ? std::string() : load.errors.front()));
  REQUIRE(load.model);
  const ObjectModel& m = *load.model;
  CHECK(m.name == "floppy");
  CHECK(m.description == "a plate with a hole");
  CHECK(m.friction == 0.8);
  CHECK(m.shape.holes.size() == 1);
  CHECK(m.size_m.isApprox(Eigen::Vector3d(0.09, 0.094, 0.003)));
  const double material = 0.09 * 0.094 - 0.03 * 0.01;
  CHECK(m.mass.mass_kg == Approx(1200 * material * 0.003));
  CHECK(m.mass.centre_of_mass_m.head<2>().norm() < 1e-12);
  CHECK(m.mass.centre_of_mass_m.z() == Approx(0.0015));
  CHECK(m.pieces.size() >= 4);
  CHECK_FALSE(m.mesh.indices.empty());
  CHECK(m.triangulation.points.size() == 8);
}

TEST_CASE("a silhouette object file loads at the given size") {
  cv::Mat image(100, 200, CV_8UC1, cv::Scalar(0));
  cv::rectangle(image, cv::Rect(10, 20, 160, 40), cv::Scalar(255), cv::FILLED);
  write_file("plate.png", "");
  cv::imwrite((fs::path(SIM_GEOMETRY_SCRATCH_DIR) / "object_files" / "plate.png").string(), image);
  const ObjectLoad load = load_object_file(write_file("plate.xml", R"(<object name="plate" thickness_m="0.01" density_kg_m3="700">
  <silhouette file="plate.png" width_m="0.08"/>
</object>)"));
  INFO((load.errors.empty() ? std::string() : load.errors.front()));
  REQUIRE(load.model);
  CHECK(load.model->size_m.x() == Approx(0.08));
  CHECK(load.model->size_m.y() == Approx(0.02));
  CHECK(load.model->friction == 0.6);  // the default
  CHECK(load.model->mass.mass_kg == Approx(700 * 0.08 * 0.02 * 0.01));
}

TEST_CASE("the collision pieces' tolerance and budget are attributes of <object>") {
  // A comb of 24 teeth 2 mm deep: over a budget of 8, its collision pieces are merged.
  std::string outline;
  for (int t = 0; t < 24; ++t) {
    const double x = 0.004 * t;
    outline += std::to_string(x) + " 0.003  " + std::to_string(x + 0.002) + " 0.003  " + std::to_string(x + 0.002) + " 0.001  " +
               std::to_string(x + 0.004) + " 0.001  ";
  }
  outline += "0.096 0  0 0";
  const std::string text = "<object name=\"comb\" thickness_m=\"0.005\" density_kg_m3=\"1000\" collision_tolerance_m=\"0.0015\"\n"
                           "        max_collision_tolerance_m=\"0.003\" max_collision_pieces=\"8\">\n  <outline>" + outline +
                           "</outline>\n</object>\n";
  const ObjectLoad load = load_object_file(write_file("comb.xml", text));
  INFO((load.errors.empty() ? std::string() : load.errors.front()));
  REQUIRE(load.model);
  const ObjectModel& m = *load.model;
  CHECK(m.collision.tolerance_m == 0.0015);
  CHECK(m.collision.max_tolerance_m == 0.003);
  CHECK(m.collision.max_pieces == 8);
  CHECK(m.exact_piece_count > 8);
  CHECK(m.pieces.size() <= 8);
  CHECK(m.collision_within_budget);
  CHECK(m.collision_error_m > 0.0);
  CHECK(m.collision_error_m <= m.collision_tolerance_m);
  CHECK(m.collision_tolerance_m <= 0.003);
  // The defaults: 0.5 mm, 2 mm, 32 pieces; a square keeps its one exact piece.
  const ObjectLoad plain = load_object_file(write_file("plain.xml", kFloppy));
  REQUIRE(plain.model);
  CHECK(plain.model->collision.tolerance_m == 0.0005);
  CHECK(plain.model->collision.max_tolerance_m == 0.002);
  CHECK(plain.model->collision.max_pieces == 32);
  CHECK(plain.model->collision_error_m == 0.0);
  CHECK(plain.model->pieces.size() == plain.model->exact_piece_count);
}

TEST_CASE("bad object files give file:line sentences") {
  SECTION("not XML") { CHECK(has_error(errors_of("<object name=\"a\"\n <outline>"), "not well-formed XML")); }
  SECTION("a missing file") {
    const ObjectLoad load = load_object_file("/nonexistent/thing.xml");
    REQUIRE(load.errors.size() == 1);
    CHECK(load.errors.front() == "/nonexistent/thing.xml: cannot open the object file");
  }
  SECTION("the wrong root") { CHECK(has_error(errors_of("<thing/>"), ":1: the root element is <thing>")); }
  SECTION("no element at all, only a comment and text (found by fuzzing: a null root was used)") {
    CHECK(has_error(errors_of("<!-- a comment -->\xf6\xc7object name=\"x\" fric23094</outline>\n"), ":1: the file has no element, expected <object>"));
  }
  SECTION("an unknown attribute, with its line") {
    const auto errors = errors_of(
        "<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\">\n"
        "  <outline colour=\"red\">0 0 1 0 0 1</outline>\n</object>");
    CHECK(has_error(errors, ":2: unknown attribute colour on <outline>"));
  }
  SECTION("an unknown element") {
    const auto errors = errors_of(
        "<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\">\n"
        "  <outline>0 0 0.1 0 0 0.1</outline>\n  <handle/>\n</object>");
    CHECK(has_error(errors, ":3: unknown element <handle>"));
  }
  SECTION("numbers out of range or not numbers") {
    const auto errors = errors_of(
        "<object name=\"a\" thickness_m=\"2\" density_kg_m3=\"heavy\" friction=\"-1\">\n"
        "  <outline>0 0 0.1 0 0 0.1</outline>\n</object>");
    CHECK(has_error(errors, ":1: thickness_m=\"2\" must be a number in [0.0005, 0.5]"));
    CHECK(has_error(errors, "density_kg_m3=\"heavy\""));
    CHECK(has_error(errors, "friction=\"-1\""));
  }
  SECTION("collision attributes out of range, inconsistent or not whole") {
    const auto range = errors_of(
        "<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\"\n  collision_tolerance_m=\"-0.001\" max_collision_tolerance_m=\"0.5\">\n"
        "  <outline>0 0 0.1 0 0 0.1</outline>\n</object>");
    CHECK(has_error(range, ":1: collision_tolerance_m=\"-0.001\" must be a number in [0, 0.02]"));
    CHECK(has_error(range, ":1: max_collision_tolerance_m=\"0.5\" must be a number in [0, 0.02]"));
    CHECK(has_error(errors_of("<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\" collision_tolerance_m=\"0.003\">\n"
                              "  <outline>0 0 0.1 0 0 0.1</outline>\n</object>"),
                    ":1: collision_tolerance_m=\"0.003\" exceeds max_collision_tolerance_m=\"0.002\"; give a larger maximum"));
    CHECK(has_error(errors_of("<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\" max_collision_pieces=\"2.5\">\n"
                              "  <outline>0 0 0.1 0 0 0.1</outline>\n</object>"),
                    ":1: max_collision_pieces=\"2.5\" must be a whole number in [1, 10000]"));
    CHECK(has_error(errors_of("<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\" max_collision_pieces=\"0\">\n"
                              "  <outline>0 0 0.1 0 0 0.1</outline>\n</object>"),
                    ":1: max_collision_pieces=\"0\" must be a number in [1, 10000]"));
    CHECK(has_error(errors_of("<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\" max_colision_pieces=\"8\">\n"
                              "  <outline>0 0 0.1 0 0 0.1</outline>\n</object>"),
                    ":1: unknown attribute max_colision_pieces on <object>"));
  }
  SECTION("a missing required attribute") {
    CHECK(has_error(errors_of("<object name=\"a\" density_kg_m3=\"1000\"><outline>0 0 1 0 0 1</outline></object>"),
                    "<object> needs thickness_m"));
  }
  SECTION("a bad name") {
    CHECK(has_error(errors_of("<object name=\"a b\" thickness_m=\"0.01\" density_kg_m3=\"1000\"><outline>0 0 0.1 0 0 0.1</outline></object>"),
                    "may only use letters"));
  }
  SECTION("an odd count of coordinates and a bad number") {
    const auto odd = errors_of(
        "<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\">\n  <outline>0 0 0.1 0 0</outline>\n</object>");
    CHECK(has_error(odd, ":2: <outline> has 5 numbers: give x y pairs"));
    const auto word = errors_of(
        "<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\">\n  <outline>0 0 x 0 0 1</outline>\n</object>");
    CHECK(has_error(word, ":2: <outline>: number 3 \"x\" is not a finite number"));
  }
  SECTION("an invalid polygon names the object's line") {
    const auto errors = errors_of(
        "<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\">\n"
        "  <outline>0 0 0.1 0.1 0.1 0 0 0.1</outline>\n</object>");
    CHECK(has_error(errors, ":1: the outline crosses or touches itself"));
  }
  SECTION("a hole outside") {
    const auto errors = errors_of(
        "<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\">\n"
        "  <outline>0 0 0.1 0 0.1 0.1 0 0.1</outline>\n  <hole>0.2 0.2 0.3 0.2 0.3 0.3</hole>\n</object>");
    CHECK(has_error(errors, "hole 1 is outside the outline"));
  }
  SECTION("no shape, or both shapes") {
    CHECK(has_error(errors_of("<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\"/>"),
                    "needs an <outline> or a <silhouette>"));
    CHECK(has_error(errors_of("<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\">\n"
                              "<outline>0 0 0.1 0 0 0.1</outline>\n<silhouette file=\"x.png\" width_m=\"0.1\"/></object>"),
                    ":3: give either <outline>"));
  }
  SECTION("a silhouette without a scale, or with a missing image") {
    CHECK(has_error(errors_of("<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\">\n"
                              "<silhouette file=\"x.png\"/></object>"),
                    ":2: <silhouette> needs exactly one of width_m"));
    CHECK(has_error(errors_of("<object name=\"a\" thickness_m=\"0.01\" density_kg_m3=\"1000\">\n"
                              "<silhouette file=\"missing.png\" width_m=\"0.1\"/></object>"),
                    "missing.png: cannot read the image"));
  }
}

TEST_CASE("a folder with bad files and repeated names reports each and keeps the good ones") {
  const fs::path dir = fs::path(SIM_GEOMETRY_SCRATCH_DIR) / "library";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "a.xml") << kFloppy;
  std::ofstream(dir / "b.xml") << kFloppy;  // the same name again
  std::ofstream(dir / "c.xml") << "<object/>";
  std::ofstream(dir / "notes.txt") << "not an object";
  const auto files = list_object_library(dir);
  REQUIRE(files.size() == 3);
  CHECK(files[0].filename() == "a.xml");
  const ObjectLibrary library = load_object_library(dir);
  CHECK(library.objects.size() == 1);
  CHECK(has_error(library.errors, "b.xml: the name \"floppy\" is already used by"));
  CHECK(has_error(library.errors, "c.xml:1: <object> needs a name"));
  CHECK(has_error(load_object_library(dir / "nothing").errors, "not a folder"));
}
