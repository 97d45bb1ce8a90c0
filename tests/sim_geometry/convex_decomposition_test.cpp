// Hertel–Mehlhorn convex decomposition (sim/geometry/convex_decomposition).
#include <catch2/catch.hpp>

#include "agarre/sim/convex_decomposition.hpp"
#include "agarre/sim/polygon_ops.hpp"
#include "shapes.hpp"

using namespace agarre::sim;
using namespace agarre::sim::test;

namespace {

std::vector<ConvexPiece> pieces_of(const PolygonWithHoles& shape) {
  std::string error;
  const auto pieces = decompose_convex(shape, &error);
  INFO(error);
  REQUIRE(pieces.has_value());
  return *pieces;
}

// Strictly convex, CCW, inside the material, and exactly covering it (areas add up).
void check_pieces(const PolygonWithHoles& shape, const std::vector<ConvexPiece>& pieces) {
  double total = 0.0;
  for (const ConvexPiece& piece : pieces) {
    const Ring& v = piece.vertices;
    REQUIRE(v.size() >= 3);
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < v.size(); ++i) {
      CHECK(turn(v[(i + v.size() - 1) % v.size()], v[i], v[(i + 1) % v.size()]) > 0.0);
      centroid += v[i] / static_cast<double>(v.size());
    }
    CHECK(in_material(shape, centroid));
    total += signed_area(v);
  }
  CHECK(total == Approx(area(shape)).epsilon(1e-9));
}

}  // namespace

TEST_CASE("a convex polygon is one piece") {
  for (const Ring& ring : {rectangle(1, 2), regular_polygon(64, 1)}) {
    const PolygonWithHoles shape{ring, {}};
    const auto pieces = pieces_of(shape);
    CHECK(pieces.size() == 1);
    check_pieces(shape, pieces);
  }
}

TEST_CASE("concave shapes give few pieces") {
  SECTION("an L is two pieces") {
    const PolygonWithHoles shape{l_shape(3, 1), {}};
    const auto pieces = pieces_of(shape);
    CHECK(pieces.size() == 2);
    check_pieces(shape, pieces);
  }
  SECTION("a comb of 5 teeth: at most 4 x the optimum 6") {
    const PolygonWithHoles shape{comb(5), {}};
    const auto pieces = pieces_of(shape);
    CHECK(pieces.size() <= 11);
    check_pieces(shape, pieces);
  }
  SECTION("a 6-point star: at most 2 x (reflex vertices) + 1") {
    const PolygonWithHoles shape{star(6, 2, 1), {}};
    const auto pieces = pieces_of(shape);
    CHECK(pieces.size() <= 7);
    check_pieces(shape, pieces);
  }
}

TEST_CASE("holes are left out of the pieces") {
  SECTION("a 32-gon ring") {
    const PolygonWithHoles shape{regular_polygon(32, 2), {clockwise(regular_polygon(32, 1))}};
    const auto pieces = pieces_of(shape);
    // Each inner vertex is reflex, and Hertel–Mehlhorn keeps at most 2 diagonals per reflex vertex.
    CHECK(pieces.size() <= 2 * 32 + 1);
    CHECK(pieces.size() >= 3);
    check_pieces(shape, pieces);
  }
  SECTION("a square with a square hole is four pieces or fewer than eight") {
    const PolygonWithHoles shape{rectangle(4, 4), {clockwise(rectangle(2, 2))}};
    const auto pieces = pieces_of(shape);
    CHECK(pieces.size() >= 4);
    CHECK(pieces.size() <= 8);
    check_pieces(shape, pieces);
  }
  SECTION("a perforated plate") {
    const PolygonWithHoles shape = perforated_plate(3, 3);
    check_pieces(shape, pieces_of(shape));
  }
}
