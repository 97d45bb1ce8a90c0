// The object library in sim/objects/ (issue 7): every file loads, and every object has the sizes,
// thickness and mass a parallel-jaw gripper of 10 cm opening can pick.
#include <catch2/catch.hpp>
#include <set>

#include "agarre/sim/object_file.hpp"
#include "agarre/sim/polygon_validation.hpp"

using namespace agarre::sim;

TEST_CASE("the object library loads without error and fits the gripper") {
  const ObjectLibrary library = load_object_library(SIM_GEOMETRY_OBJECTS_DIR);
  for (const std::string& error : library.errors) UNSCOPED_INFO(error);
  CHECK(library.errors.empty());
  CHECK(library.objects.size() >= 30);
  int silhouettes = 0;
  int with_holes = 0;
  for (const ObjectModel& object : library.objects) {
    INFO(object.name << ": " << object.size_m.transpose() << " m, min width " << object.min_width_m << " m, " << object.mass.mass_kg << " kg, "
                     << object.pieces.size() << " pieces");
    const double longest = object.size_m.head<2>().maxCoeff();
    CHECK(longest >= 0.03 - 1e-9);
    CHECK(longest <= 0.15 + 1e-9);
    CHECK(object.min_width_m <= 0.09 + 1e-9);  // the fingers (10 cm opening) close across it; the floppy disk is 9 cm
    CHECK(object.thickness_m >= 0.003 - 1e-12);
    CHECK(object.thickness_m <= 0.025 + 1e-12);
    CHECK(object.density_kg_m3 >= 100.0);
    CHECK(object.density_kg_m3 <= 9000.0);
    CHECK(object.mass.mass_kg >= 0.001);
    CHECK(object.mass.mass_kg <= 0.6);
    CHECK(object.friction >= 0.2);
    CHECK(object.friction <= 1.2);
    CHECK(validate(object.shape).empty());
    CHECK(object.pieces.size() >= 1);
    CHECK(object.pieces.size() <= 100);  // children of one Bullet compound
    CHECK_FALSE(object.description.empty());
    if (!object.shape.holes.empty()) ++with_holes;
    if (object.name == "mpeg7_cup") CHECK(object.shape.holes.size() == 1);  // a hole traced from an image
    if (object.source_file.string().find("mpeg7_") != std::string::npos) ++silhouettes;
  }
  CHECK(silhouettes >= 8);
  CHECK(with_holes >= 4);
}
