#include "test_meshes.hpp"

#include <cmath>

namespace agarre::sim::test {
namespace {

// Appends the flat polygon p[0..n) (counter-clockwise seen from outside) as a fan.
void add_face(TriangleMesh& mesh, const std::vector<Eigen::Vector3f>& p) {
  const Eigen::Vector3f normal = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
  const auto first = static_cast<std::uint32_t>(mesh.positions.size());
  for (const Eigen::Vector3f& q : p) {
    mesh.positions.push_back(q);
    mesh.normals.push_back(normal);
  }
  for (std::uint32_t i = 1; i + 1 < p.size(); ++i) {
    mesh.indices.insert(mesh.indices.end(), {first, first + i, first + i + 1});
  }
}

// The prism over the counter-clockwise polygon `ring` (z = 0), from z = 0 to z = height.
TriangleMesh prism(const std::vector<Eigen::Vector2f>& ring, float height) {
  TriangleMesh mesh;
  std::vector<Eigen::Vector3f> top;
  std::vector<Eigen::Vector3f> bottom;
  for (const Eigen::Vector2f& p : ring) top.emplace_back(p.x(), p.y(), height);
  for (auto it = ring.rbegin(); it != ring.rend(); ++it) bottom.emplace_back(it->x(), it->y(), 0.0F);
  add_face(mesh, top);
  add_face(mesh, bottom);
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Eigen::Vector2f& a = ring[i];
    const Eigen::Vector2f& b = ring[(i + 1) % ring.size()];
    add_face(mesh, {{a.x(), a.y(), 0.0F}, {b.x(), b.y(), 0.0F}, {b.x(), b.y(), height}, {a.x(), a.y(), height}});
  }
  return mesh;
}

}  // namespace

TriangleMesh box(const Eigen::Vector3d& size_m) {
  const auto hx = static_cast<float>(size_m.x() / 2);
  const auto hy = static_cast<float>(size_m.y() / 2);
  return prism({{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}, static_cast<float>(size_m.z()));
}

TriangleMesh cylinder(double radius_m, double height_m, int segments) {
  std::vector<Eigen::Vector2f> ring;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    ring.emplace_back(static_cast<float>(radius_m * std::cos(a)), static_cast<float>(radius_m * std::sin(a)));
  }
  return prism(ring, static_cast<float>(height_m));
}

TriangleMesh plane(double half_side_m) {
  TriangleMesh mesh;
  const auto h = static_cast<float>(half_side_m);
  add_face(mesh, {{-h, -h, 0.0F}, {h, -h, 0.0F}, {h, h, 0.0F}, {-h, h, 0.0F}});
  return mesh;
}

std::vector<Eigen::Vector3d> vertices(const TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector3f& p : mesh.positions) out.push_back(p.cast<double>());
  return out;
}

}  // namespace agarre::sim::test
