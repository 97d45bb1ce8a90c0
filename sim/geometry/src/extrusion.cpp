#include "agarre/sim/extrusion.hpp"

namespace agarre::sim {

namespace {

void add_cap(TriangleMesh& mesh, const Triangulation& triangulation, float z, bool facing_up) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  const Eigen::Vector3f normal(0.0f, 0.0f, facing_up ? 1.0f : -1.0f);
  for (const Eigen::Vector2d& p : triangulation.points) {
    mesh.positions.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), z);
    mesh.normals.push_back(normal);
  }
  for (const auto& t : triangulation.triangles) {
    // Seen from below, the bottom cap's counter-clockwise triangles turn clockwise: reverse them.
    mesh.indices.insert(mesh.indices.end(), {base + t[0], base + (facing_up ? t[1] : t[2]), base + (facing_up ? t[2] : t[1])});
  }
}

// Material is on the left of every edge (outer CCW, holes CW), so the outward normal is on the right.
void add_walls(TriangleMesh& mesh, const Ring& ring, float top) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2d& p = ring[i];
    const Eigen::Vector2d& q = ring[(i + 1) % ring.size()];
    const Eigen::Vector2d d = (q - p).normalized();
    const Eigen::Vector3f normal(static_cast<float>(d.y()), static_cast<float>(-d.x()), 0.0f);
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    const float px = static_cast<float>(p.x()), py = static_cast<float>(p.y());
    const float qx = static_cast<float>(q.x()), qy = static_cast<float>(q.y());
    mesh.positions.insert(mesh.positions.end(),
                          {{px, py, 0.0f}, {qx, qy, 0.0f}, {qx, qy, top}, {px, py, top}});
    mesh.normals.insert(mesh.normals.end(), 4, normal);
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
}

}  // namespace

TriangleMesh extrude(const PolygonWithHoles& shape, const Triangulation& triangulation, double thickness_m) {
  TriangleMesh mesh;
  const float top = static_cast<float>(thickness_m);
  add_cap(mesh, triangulation, 0.0f, false);
  add_cap(mesh, triangulation, top, true);
  add_walls(mesh, shape.outer, top);
  for (const Ring& hole : shape.holes) add_walls(mesh, hole, top);
  return mesh;
}

std::optional<TriangleMesh> extrude(const PolygonWithHoles& shape, double thickness_m, std::string* error) {
  const std::optional<Triangulation> triangulation = triangulate(shape, error);
  if (!triangulation) return std::nullopt;
  return extrude(shape, *triangulation, thickness_m);
}

}  // namespace agarre::sim
