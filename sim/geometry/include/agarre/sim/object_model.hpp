// A simulated object (thesis §1.2.1): the shape in the object frame, its extrusion thickness,
// material, convex pieces for the physics, mesh for the renderer, and mass properties.
//
// Object frame: origin at the area centroid of the shape, x and y in the shape's plane (the table
// plane when the object lies flat), z up; the bottom face at z = 0, the top face at z = thickness.
// The centre of mass is therefore (0, 0, thickness / 2).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "agarre/sim/mass_properties.hpp"
#include "agarre/sim/mesh.hpp"
#include "agarre/sim/polygon.hpp"
#include "agarre/sim/triangulation.hpp"

namespace agarre::sim {

struct ObjectModel {
  std::string name;
  std::string description;
  std::filesystem::path source_file;  // the object file (empty for shapes made in code)
  PolygonWithHoles shape;             // object frame, normalised, redundant vertices removed
  double thickness_m = 0.0;
  double density_kg_m3 = 0.0;
  double friction = 0.0;              // Coulomb coefficient, Bullet's per-body friction
  Triangulation triangulation;        // of `shape`: the renderer's caps
  std::vector<ConvexPiece> pieces;    // of `shape`: one convex prism each, z in [0, thickness]
  TriangleMesh mesh;                  // closed, flat-shaded, object frame
  MassProperties mass;                // object frame (centre of mass at (0, 0, thickness / 2))
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // bounding box extents along x, y, z
  double min_width_m = 0.0;  // narrowest width across any direction in the plane (minimum_width)
};

struct ObjectLoad {
  std::optional<ObjectModel> model;  // set iff errors is empty
  std::vector<std::string> errors;   // sentences, "file:line: ..." for files
};

struct ObjectParameters {
  std::string name;
  std::string description;
  double thickness_m = 0.0;
  double density_kg_m3 = 0.0;
  double friction = 0.6;
};

// Validates `shape` (any frame, any orientation), centres it on its area centroid and computes
// everything else. `where` prefixes the errors (e.g. "objects/key.xml:3").
ObjectLoad make_object_model(const ObjectParameters& parameters, PolygonWithHoles shape,
                             const std::filesystem::path& source_file = {}, const std::string& where = {});

}  // namespace agarre::sim
