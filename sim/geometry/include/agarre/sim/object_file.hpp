// Object files (thesis §1.2.1): an XML description of one object, from a polygon with holes or a
// silhouette image. Format (docs/sim.md, "Object library"):
//   <object name="floppy_disk" description="..." thickness_m="0.0033" density_kg_m3="1200" friction="0.8">
//     <outline>x y x y ...</outline>   metres
//     <hole>x y ...</hole>             zero or more
//   </object>
// or, instead of outline and holes,
//     <silhouette file="silhouettes/Bone-1.png" width_m="0.10" simplify_px="1.0" min_hole_px="20"/>
// (width_m: the longest side of the bounding box; or metres_per_pixel). Paths are relative to
// the object file. Optional on <object>: collision_tolerance_m (0.0005), max_collision_tolerance_m
// (0.002) and max_collision_pieces (32), the collision pieces' error and budget
// (collision_pieces.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "agarre/sim/object_model.hpp"

namespace agarre::sim {

// Every error is "file:line: sentence"; unknown elements and attributes and out-of-range numbers
// are errors.
ObjectLoad load_object_file(const std::filesystem::path& file);

// The *.xml files of `dir` (not recursive), sorted by name; empty if `dir` is not a folder.
std::vector<std::filesystem::path> list_object_library(const std::filesystem::path& dir);

struct ObjectLibrary {
  std::vector<ObjectModel> objects;  // the good files, in list_object_library() order
  std::vector<std::string> errors;   // every bad file's errors, and repeated names
};

// Loads every file of list_object_library(dir); a bad file does not stop the others.
ObjectLibrary load_object_library(const std::filesystem::path& dir);

}  // namespace agarre::sim
