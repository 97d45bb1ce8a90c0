#include "shapes.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "agarre/sim/polygon_ops.hpp"

namespace agarre::sim::test {

Ring rectangle(double width, double height, double cx, double cy) {
  return {{cx - width / 2, cy - height / 2}, {cx + width / 2, cy - height / 2}, {cx + width / 2, cy + height / 2},
          {cx - width / 2, cy + height / 2}};
}

Ring regular_polygon(int sides, double radius, double cx, double cy) {
  Ring ring;
  for (int i = 0; i < sides; ++i) {
    const double angle = 2.0 * M_PI * i / sides;
    ring.emplace_back(cx + radius * std::cos(angle), cy + radius * std::sin(angle));
  }
  return ring;
}

Ring star(int points, double outer_radius, double inner_radius) {
  Ring ring;
  for (int i = 0; i < 2 * points; ++i) {
    const double angle = M_PI * i / points;
    const double r = i % 2 == 0 ? outer_radius : inner_radius;
    ring.emplace_back(r * std::cos(angle), r * std::sin(angle));
  }
  return ring;
}

Ring clockwise(Ring ring) {
  std::reverse(ring.begin(), ring.end());
  return ring;
}

Ring l_shape(double w, double a) { return {{0, 0}, {w, 0}, {w, a}, {a, a}, {a, w}, {0, w}}; }

Ring comb(int teeth) {
  Ring ring{{0, 0}, {2.0 * teeth - 1.0, 0}};
  for (int t = teeth - 1; t >= 0; --t) {
    const double x = 2.0 * t;
    ring.emplace_back(x + 1.0, 4.0);
    ring.emplace_back(x, 4.0);
    if (t > 0) {
      ring.emplace_back(x, 1.0);
      ring.emplace_back(x - 1.0, 1.0);
    }
  }
  return ring;
}

PolygonWithHoles perforated_plate(int nx, int ny) {
  PolygonWithHoles plate;
  plate.outer = {{0, 0}, {2.0 * nx + 1, 0}, {2.0 * nx + 1, 2.0 * ny + 1}, {0, 2.0 * ny + 1}};
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) plate.holes.push_back(clockwise(rectangle(1.0, 1.0, 2.0 * i + 1.5, 2.0 * j + 1.5)));
  }
  return plate;
}

namespace {
bool inside(const Ring& ring, const Eigen::Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    if ((ring[i].y() > p.y()) != (ring[j].y() > p.y()) &&
        p.x() < ring[i].x() + (p.y() - ring[i].y()) * (ring[j].x() - ring[i].x()) / (ring[j].y() - ring[i].y()))
      in = !in;
  }
  return in;
}
}  // namespace

bool in_material(const PolygonWithHoles& shape, const Eigen::Vector2d& p) {
  if (!inside(shape.outer, p)) return false;
  return std::none_of(shape.holes.begin(), shape.holes.end(), [&](const Ring& hole) { return inside(hole, p); });
}

void check_triangulation(const PolygonWithHoles& shape, const Triangulation& triangulation) {
  double total = 0.0;
  for (const auto& t : triangulation.triangles) {
    const Ring triangle{triangulation.points[t[0]], triangulation.points[t[1]], triangulation.points[t[2]]};
    const double a = signed_area(triangle);
    INFO("triangle " << t[0] << " " << t[1] << " " << t[2]);
    CHECK(a > 0.0);
    CHECK(in_material(shape, (triangle[0] + triangle[1] + triangle[2]) / 3.0));
    total += a;
  }
  CHECK(total == Approx(area(shape)).epsilon(1e-9));
}

}  // namespace agarre::sim::test
