#include "primitive_meshes.hpp"

#include <cmath>
#include <numbers>

#include "agarre/sim/extrusion.hpp"

namespace agarre::sim {

namespace {

// The extrusion of `outline` (counter-clockwise) over `height`, centred on z = 0.
TriangleMesh centred_prism(const Ring& outline, double height) {
  PolygonWithHoles shape{outline, {}};
  auto mesh = extrude(shape, height);
  if (!mesh) return {};
  for (auto& p : mesh->positions) p.z() -= static_cast<float>(height / 2);
  return *mesh;
}

TriangleMesh sphere_mesh(double radius) {
  constexpr int kRings = 12, kSegments = 24;
  TriangleMesh m;
  for (int i = 0; i <= kRings; ++i) {
    const double theta = std::numbers::pi * i / kRings;
    for (int j = 0; j <= kSegments; ++j) {
      const double phi = 2 * std::numbers::pi * j / kSegments;
      const Eigen::Vector3f n(static_cast<float>(std::sin(theta) * std::cos(phi)),
                              static_cast<float>(std::sin(theta) * std::sin(phi)), static_cast<float>(std::cos(theta)));
      m.positions.push_back(n * static_cast<float>(radius));
      m.normals.push_back(n);
    }
  }
  const auto at = [](int i, int j) { return static_cast<std::uint32_t>(i * (kSegments + 1) + j); };
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      // Counter-clockwise seen from outside.
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.indices.insert(m.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

}  // namespace

TriangleMesh box_mesh(const Eigen::Vector3d& size_m) {
  const double x = size_m.x() / 2, y = size_m.y() / 2;
  return centred_prism({{-x, -y}, {x, -y}, {x, y}, {-x, y}}, size_m.z());
}

TriangleMesh robot_shape_mesh(const RobotShape& shape) {
  switch (shape.kind) {
    case RobotShape::Kind::box:
      return box_mesh(shape.size_m);
    case RobotShape::Kind::cylinder: {
      constexpr int kSides = 24;
      Ring circle;
      for (int i = 0; i < kSides; ++i) {
        const double a = 2 * std::numbers::pi * i / kSides;
        circle.emplace_back(shape.size_m.x() * std::cos(a), shape.size_m.x() * std::sin(a));
      }
      return centred_prism(circle, shape.size_m.y());
    }
    case RobotShape::Kind::sphere:
      return sphere_mesh(shape.size_m.x());
  }
  return {};
}

}  // namespace agarre::sim
