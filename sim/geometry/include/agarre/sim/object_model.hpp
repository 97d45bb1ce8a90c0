// A simulated object (thesis §1.2.1): the shape in the object frame, its extrusion thickness,
// material, convex pieces for the physics, mesh for the renderer, and mass properties. The mesh,
// the mass properties and `shape` are exact; the collision pieces may approximate the shape
// within a stated error to keep within a piece budget (issue 24, collision_pieces.hpp).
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

#include "agarre/sim/collision_pieces.hpp"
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
  // The collision pieces, one convex prism each, z in [0, thickness]: the exact convex
  // decomposition of `shape` when it has at most collision.max_pieces pieces, otherwise the
  // approximate one of collision_pieces() (they may overlap; their union is within
  // collision_error_m of `shape`).
  std::vector<ConvexPiece> pieces;
  CollisionOptions collision;            // the options they were built with
  std::size_t exact_piece_count = 0;     // pieces of the exact decomposition (Hertel–Mehlhorn)
  double collision_error_m = 0.0;        // measured boundary Hausdorff distance to `shape`; 0 when exact
  double collision_tolerance_m = 0.0;    // the tolerance met (raised for the budget at most to collision.max_tolerance_m); 0 when exact
  bool collision_within_budget = true;   // pieces.size() <= collision.max_pieces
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
  CollisionOptions collision;  // the collision pieces' tolerance and budget
};

// Validates `shape` (any frame, any orientation), centres it on its area centroid and computes
// everything else. `where` prefixes the errors (e.g. "objects/key.xml:3").
ObjectLoad make_object_model(const ObjectParameters& parameters, PolygonWithHoles shape,
                             const std::filesystem::path& source_file = {}, const std::string& where = {});

}  // namespace agarre::sim
