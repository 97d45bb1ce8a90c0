// The extruded mesh is closed, outward-facing and has the prism's volume (sim/geometry/extrusion).
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <map>
#include <tuple>

#include "agarre/sim/extrusion.hpp"
#include "agarre/sim/polygon_ops.hpp"
#include "shapes.hpp"

using namespace agarre::sim;
using namespace agarre::sim::test;

namespace {

TriangleMesh extruded(const PolygonWithHoles& shape, double t) {
  std::string error;
  const auto mesh = extrude(shape, t, &error);
  INFO(error);
  REQUIRE(mesh.has_value());
  return *mesh;
}

// Closed and consistently wound: with vertices welded by position, every directed edge appears
// once and its reverse once.
void check_closed(const TriangleMesh& mesh) {
  std::map<std::tuple<float, float, float>, int> weld;
  std::vector<int> id(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto key = std::make_tuple(mesh.positions[i].x(), mesh.positions[i].y(), mesh.positions[i].z());
    id[i] = weld.emplace(key, static_cast<int>(weld.size())).first->second;
  }
  std::map<std::pair<int, int>, int> directed;
  REQUIRE(mesh.indices.size() % 3 == 0);
  for (std::size_t f = 0; f < mesh.indices.size(); f += 3) {
    for (int k = 0; k < 3; ++k) ++directed[{id[mesh.indices[f + k]], id[mesh.indices[f + (k + 1) % 3]]}];
  }
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) ++bad;
  }
  CHECK(bad == 0);
}

// Divergence theorem: V = Σ p0 · (p1 × p2) / 6 over outward triangles.
double volume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (std::size_t f = 0; f < mesh.indices.size(); f += 3) {
    const Eigen::Vector3d a = mesh.positions[mesh.indices[f]].cast<double>();
    const Eigen::Vector3d b = mesh.positions[mesh.indices[f + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions[mesh.indices[f + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

// Each stored normal is unit and agrees with its triangle's winding.
void check_normals(const TriangleMesh& mesh) {
  REQUIRE(mesh.normals.size() == mesh.positions.size());
  int bad = 0;
  for (std::size_t f = 0; f < mesh.indices.size(); f += 3) {
    const Eigen::Vector3f a = mesh.positions[mesh.indices[f]];
    const Eigen::Vector3f face = (mesh.positions[mesh.indices[f + 1]] - a).cross(mesh.positions[mesh.indices[f + 2]] - a);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f n = mesh.normals[mesh.indices[f + k]];
      if (std::abs(n.norm() - 1.0f) > 1e-5f || n.dot(face.normalized()) < 0.999f) ++bad;
    }
  }
  CHECK(bad == 0);
}

}  // namespace

TEST_CASE("extruded shapes are closed, outward and of volume area x thickness") {
  const double t = 0.01;
  const std::vector<PolygonWithHoles> shapes{
      {rectangle(0.1, 0.05), {}},
      {l_shape(0.06, 0.015), {}},
      {star(5, 0.05, 0.02), {}},
      {regular_polygon(48, 0.04), {clockwise(regular_polygon(48, 0.02))}},
      perforated_plate(3, 2),
  };
  for (const PolygonWithHoles& shape : shapes) {
    const TriangleMesh mesh = extruded(shape, t);
    check_closed(mesh);
    check_normals(mesh);
    CHECK(volume(mesh) == Approx(area(shape) * t).epsilon(1e-5));
  }
}

TEST_CASE("the walls of a hole face into the hole") {
  const PolygonWithHoles ring{regular_polygon(24, 0.04), {clockwise(regular_polygon(24, 0.02))}};
  const TriangleMesh mesh = extruded(ring, 0.005);
  int inner_walls = 0;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3f& p = mesh.positions[i];
    const Eigen::Vector3f& n = mesh.normals[i];
    if (std::abs(n.z()) > 0.5f) continue;  // a cap
    const bool inner = p.head<2>().norm() < 0.03f;
    if (inner) ++inner_walls;
    // Outer walls point away from the centre, hole walls towards it.
    CHECK((inner ? -1.0f : 1.0f) * n.head<2>().dot(p.head<2>()) > 0.0f);
  }
  CHECK(inner_walls == 24 * 4);
}

TEST_CASE("caps lie at z = 0 and z = thickness") {
  const TriangleMesh mesh = extruded({rectangle(1, 1), {}}, 0.02);
  for (const Eigen::Vector3f& p : mesh.positions) CHECK((p.z() == 0.0f || p.z() == 0.02f));
  CHECK(mesh.indices.size() == 3 * (2 * 2 + 4 * 2));
}
