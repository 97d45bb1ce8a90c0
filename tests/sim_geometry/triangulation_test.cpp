// Ear clipping with bridged holes (sim/geometry/triangulation).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "agarre/sim/polygon_ops.hpp"
#include "agarre/sim/polygon_validation.hpp"
#include "agarre/sim/triangulation.hpp"
#include "shapes.hpp"

using namespace agarre::sim;
using namespace agarre::sim::test;

namespace {
Triangulation triangulated(const PolygonWithHoles& shape) {
  std::string error;
  const auto t = triangulate(shape, &error);
  INFO(error);
  REQUIRE(t.has_value());
  return *t;
}
}  // namespace

TEST_CASE("a simple polygon of n vertices gives n - 2 triangles") {
  for (const Ring& ring : {rectangle(1, 2), l_shape(3, 1), comb(5), star(7, 3, 1), regular_polygon(40, 1)}) {
    const PolygonWithHoles shape{ring, {}};
    const Triangulation t = triangulated(shape);
    CHECK(t.triangles.size() == ring.size() - 2);
    check_triangulation(shape, t);
  }
}

TEST_CASE("holes are bridged: n vertices and h holes give n + 2h - 2 triangles") {
  SECTION("a ring") {
    const PolygonWithHoles shape{regular_polygon(32, 2), {clockwise(regular_polygon(32, 1))}};
    const Triangulation t = triangulated(shape);
    CHECK(t.triangles.size() == 64 + 2 - 2);
    check_triangulation(shape, t);
  }
  SECTION("a perforated plate, holes aligned with each other and with the outline") {
    const PolygonWithHoles shape = perforated_plate(4, 3);
    const Triangulation t = triangulated(shape);
    CHECK(t.triangles.size() == 4 + 12 * 4 + 2 * 12 - 2);
    check_triangulation(shape, t);
  }
  SECTION("holes in a concave outline") {
    PolygonWithHoles shape{comb(4), {}};
    for (int k = 0; k < 4; ++k) shape.holes.push_back(clockwise(rectangle(0.4, 0.4, 2.0 * k + 0.5, 3.0)));
    REQUIRE(validate(shape).empty());
    check_triangulation(shape, triangulated(shape));
  }
}

TEST_CASE("collinear vertices are kept and do not break the clipping") {
  // A square with extra vertices on every edge, and a hole likewise.
  Ring outer;
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 5; ++k) {
      const double s = k / 5.0 * 4.0;
      const Eigen::Vector2d corners[4] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
      const Eigen::Vector2d a = corners[side], b = corners[(side + 1) % 4];
      outer.push_back(a + (b - a) * s / 4.0);
    }
  }
  PolygonWithHoles shape{outer, {clockwise({{1, 1}, {2, 1}, {3, 1}, {3, 3}, {1, 3}})}};
  const Triangulation t = triangulated(shape);
  check_triangulation(shape, t);
  // No vertex dropped: every point is used by some triangle (no T-junction in the caps).
  std::vector<bool> used(t.points.size());
  for (const auto& tri : t.triangles) used[tri[0]] = used[tri[1]] = used[tri[2]] = true;
  CHECK(std::count(used.begin(), used.end(), false) == 0);
}

TEST_CASE("random star-shaped polygons with random holes triangulate") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> radius(0.5, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    PolygonWithHoles shape;
    const int n = 8 + trial;
    for (int i = 0; i < n; ++i) {
      const double angle = 2.0 * M_PI * i / n;
      const double r = 2.0 * radius(random);
      shape.outer.emplace_back(r * std::cos(angle), r * std::sin(angle));
    }
    if (trial % 2 == 0) shape.holes.push_back(clockwise(regular_polygon(6, 0.3, 0.0, 0.0)));
    REQUIRE(validate(shape).empty());
    INFO("trial " << trial);
    check_triangulation(shape, triangulated(shape));
  }
}

TEST_CASE("the ring offsets index the outline then each hole") {
  const PolygonWithHoles shape = perforated_plate(2, 1);
  CHECK(ring_offsets(shape) == std::vector<std::uint32_t>{0, 4, 8, 12});
}

TEST_CASE("invalid shapes do not crash the triangulation: an answer or a sentence") {
  const std::vector<PolygonWithHoles> bad{
      {{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}},                                  // a bow tie
      {rectangle(1, 1), {clockwise(rectangle(0.2, 0.2, 5, 5))}},              // a hole outside
      {clockwise(rectangle(1, 1)), {}},                                       // not normalised
      {{{0, 0}, {1, 0}}, {}},                                                 // two vertices
      {rectangle(2, 2), {clockwise(rectangle(1, 1)), clockwise(rectangle(1, 1))}},  // equal holes
  };
  for (const PolygonWithHoles& shape : bad) {
    std::string error;
    const auto t = triangulate(shape, &error);
    CHECK((t.has_value() || !error.empty()));
  }
}
