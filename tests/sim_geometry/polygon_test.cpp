// Polygon measures and validation (sim/geometry/polygon_ops, polygon_validation).
#include <catch2/catch.hpp>
#include <cmath>

#include "agarre/sim/polygon_ops.hpp"
#include "agarre/sim/polygon_validation.hpp"
#include "shapes.hpp"

using namespace agarre::sim;
using namespace agarre::sim::test;

namespace {
bool mentions(const std::vector<std::string>& errors, const std::string& text) {
  for (const std::string& e : errors) {
    if (e.find(text) != std::string::npos) return true;
  }
  return false;
}
}  // namespace

TEST_CASE("signed area is positive counter-clockwise and negative clockwise") {
  CHECK(signed_area(rectangle(2.0, 3.0)) == Approx(6.0));
  CHECK(signed_area(clockwise(rectangle(2.0, 3.0))) == Approx(-6.0));
  CHECK(signed_area(l_shape(3.0, 1.0)) == Approx(5.0));
  // Far from the origin the area stays exact (no cancellation).
  CHECK(signed_area(rectangle(1e-3, 1e-3, 1e4, 1e4)) == Approx(1e-6).epsilon(1e-6));
}

TEST_CASE("orientation normalisation makes the outline CCW and the holes CW") {
  PolygonWithHoles shape{clockwise(rectangle(4, 4)), {rectangle(1, 1)}};
  normalise_orientation(shape);
  CHECK(signed_area(shape.outer) > 0.0);
  CHECK(signed_area(shape.holes[0]) < 0.0);
  CHECK(area(shape) == Approx(15.0));
}

TEST_CASE("redundant vertices are removed, spikes are not") {
  const Ring with_extras{{0, 0}, {1, 0}, {2, 0}, {2, 0}, {2, 1}, {0, 1}, {0, 0.5}};
  CHECK(remove_redundant_vertices(with_extras).size() == 4);
}

TEST_CASE("valid shapes pass validation") {
  CHECK(validate({rectangle(1, 1), {}}).empty());
  CHECK(validate({l_shape(3, 1), {}}).empty());
  CHECK(validate(perforated_plate(3, 2)).empty());
  CHECK(validate({star(5, 2, 1), {}}).empty());
}

TEST_CASE("validation names each problem") {
  SECTION("too few vertices") {
    const auto errors = validate({{{0, 0}, {1, 0}}, {}});
    CHECK(mentions(errors, "the outline has 2 vertices"));
  }
  SECTION("a bow tie crosses itself") {
    const auto errors = validate({{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}});
    CHECK(mentions(errors, "the outline crosses or touches itself"));
  }
  SECTION("a repeated vertex is a degenerate edge") {
    const auto errors = validate({{{0, 0}, {1, 0}, {1, 0}, {0, 1}}, {}});
    CHECK(mentions(errors, "shorter than"));
  }
  SECTION("a spike turns back") {
    const auto errors = validate({{{0, 0}, {2, 0}, {1, 0}, {1, 1}}, {}});
    CHECK(!errors.empty());
  }
  SECTION("a hole outside the outline") {
    const auto errors = validate({rectangle(1, 1), {clockwise(rectangle(0.2, 0.2, 5, 5))}});
    CHECK(mentions(errors, "hole 1 is outside the outline"));
  }
  SECTION("a hole touching the outline") {
    const auto errors = validate({rectangle(2, 2), {clockwise(rectangle(1, 1, 0.5, 0))}});
    CHECK(mentions(errors, "hole 1 crosses or touches the outline"));
  }
  SECTION("overlapping holes") {
    const auto errors = validate({rectangle(4, 4), {clockwise(rectangle(1, 1)), clockwise(rectangle(1, 1, 0.5, 0.5))}});
    CHECK(mentions(errors, "hole 1 and hole 2 cross or touch"));
  }
  SECTION("a hole inside another hole") {
    const auto errors = validate({rectangle(4, 4), {clockwise(rectangle(2, 2)), clockwise(rectangle(0.5, 0.5))}});
    CHECK(mentions(errors, "is inside the other"));
  }
  SECTION("not a number") {
    const auto errors = validate({{{0, 0}, {NAN, 0}, {0, 1}}, {}});
    CHECK(mentions(errors, "not a finite number"));
  }
}

TEST_CASE("convex hull and minimum width") {
  const Ring hull = convex_hull(l_shape(3.0, 1.0));
  CHECK(hull.size() == 5);
  CHECK(signed_area(hull) == Approx(9.0 - 2.0));
  CHECK(minimum_width(rectangle(4.0, 1.0)) == Approx(1.0));
  // A thin bar on the diagonal: narrow although its bounding box is square.
  const Ring diagonal{{0, 0}, {0.1, 0.1}, {0.1, 0.11}, {0, 0.01}};
  CHECK(minimum_width(diagonal) == Approx(0.01 / std::sqrt(2.0)).epsilon(1e-6));
  CHECK(minimum_width(regular_polygon(400, 1.0)) == Approx(2.0).epsilon(1e-4));
}
