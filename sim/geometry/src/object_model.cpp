#include "agarre/sim/object_model.hpp"

#include <cmath>

#include "agarre/sim/convex_decomposition.hpp"
#include "agarre/sim/extrusion.hpp"
#include "agarre/sim/polygon_ops.hpp"
#include "agarre/sim/polygon_validation.hpp"

namespace agarre::sim {

ObjectLoad make_object_model(const ObjectParameters& parameters, PolygonWithHoles shape,
                             const std::filesystem::path& source_file, const std::string& where) {
  ObjectLoad load;
  const std::string prefix = where.empty() ? std::string() : where + ": ";
  const auto fail = [&](const std::string& message) { load.errors.push_back(prefix + message); };
  if (parameters.name.empty()) fail("the object has no name");
  if (!(parameters.thickness_m > 0.0) || !std::isfinite(parameters.thickness_m)) fail("thickness_m must be positive");
  if (!(parameters.density_kg_m3 > 0.0) || !std::isfinite(parameters.density_kg_m3)) fail("density_kg_m3 must be positive");
  if (!(parameters.friction >= 0.0) || !std::isfinite(parameters.friction)) fail("friction must be zero or positive");
  if (const std::string problem = check_collision_options(parameters.collision); !problem.empty()) fail(problem);

  shape = remove_redundant_vertices(shape);
  normalise_orientation(shape);
  for (const std::string& problem : validate(shape)) fail(problem);
  if (!load.errors.empty()) return load;

  ObjectModel model;
  model.name = parameters.name;
  model.description = parameters.description;
  model.source_file = source_file;
  model.thickness_m = parameters.thickness_m;
  model.density_kg_m3 = parameters.density_kg_m3;
  model.friction = parameters.friction;
  translate(shape, -area_moments(shape).centroid_m);
  model.shape = std::move(shape);

  std::string error;
  std::optional<Triangulation> triangulation = triangulate(model.shape, &error);
  if (!triangulation) {
    fail(error);
    return load;
  }
  model.triangulation = std::move(*triangulation);
  CollisionPieces collision = collision_pieces(model.shape, merge_into_convex_pieces(model.triangulation), parameters.collision);
  model.pieces = std::move(collision.pieces);
  model.collision = parameters.collision;
  model.exact_piece_count = collision.exact_piece_count;
  model.collision_error_m = collision.error_m;
  model.collision_tolerance_m = collision.tolerance_m;
  model.collision_within_budget = collision.within_budget;
  model.mesh = extrude(model.shape, model.triangulation, model.thickness_m);
  model.mass = prism_mass_properties(model.shape, model.thickness_m, model.density_kg_m3);
  const BoundingBox box = bounding_box(model.shape.outer);
  model.size_m = {box.size().x(), box.size().y(), model.thickness_m};
  model.min_width_m = minimum_width(model.shape.outer);
  load.model = std::move(model);
  return load;
}

}  // namespace agarre::sim
