// Collision pieces with a piece budget and an error bound (sim/geometry/collision_pieces, issue
// 24): the contact-geometry error is measured here again, independently (sampled boundaries,
// brute-force distances), and must be within the tolerance; the budget holds; the pieces are
// convex, counter-clockwise and cover the shape to within the error; simple shapes keep their
// exact pieces.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "agarre/sim/boundary_distance.hpp"
#include "agarre/sim/collision_pieces.hpp"
#include "agarre/sim/convex_decomposition.hpp"
#include "agarre/sim/object_file.hpp"
#include "agarre/sim/object_model.hpp"
#include "agarre/sim/outline_simplification.hpp"
#include "agarre/sim/polygon_ops.hpp"
#include "agarre/sim/polygon_validation.hpp"
#include "agarre/sim/silhouette.hpp"
#include "shapes.hpp"

using namespace agarre::sim;
using namespace agarre::sim::test;
namespace fs = std::filesystem;

namespace {

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0.0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Strictly inside, or (closed) inside or on the boundary.
bool in_piece(const Ring& piece, const Eigen::Vector2d& p, bool closed = false) {
  for (std::size_t k = 0; k < piece.size(); ++k) {
    const double side = cross(piece[(k + 1) % piece.size()] - piece[k], p - piece[k]);
    if (closed ? side < -1e-15 : side <= 0.0) return false;
  }
  return true;
}

// Nearest-point distances to a point set, by a sweep over the points sorted by x.
class PointSet {
 public:
  explicit PointSet(std::vector<Eigen::Vector2d> points) : points_(std::move(points)) {
    std::sort(points_.begin(), points_.end(), [](const auto& a, const auto& b) { return a.x() < b.x(); });
  }
  double distance(const Eigen::Vector2d& p) const {
    const auto start = std::lower_bound(points_.begin(), points_.end(), p.x(), [](const auto& q, double x) { return q.x() < x; });
    double best = HUGE_VAL;
    for (auto it = start; it != points_.end() && it->x() - p.x() < best; ++it) best = std::min(best, (*it - p).norm());
    for (auto it = start; it != points_.begin();) {
      --it;
      if (p.x() - it->x() >= best) break;
      best = std::min(best, (*it - p).norm());
    }
    return best;
  }

 private:
  std::vector<Eigen::Vector2d> points_;
};

std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges_of(const PolygonWithHoles& shape) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edges;
  const auto add = [&](const Ring& r) {
    for (std::size_t k = 0; k < r.size(); ++k) edges.emplace_back(r[k], r[(k + 1) % r.size()]);
  };
  add(shape.outer);
  for (const Ring& hole : shape.holes) add(hole);
  return edges;
}

double distance_to_shape_boundary(const PolygonWithHoles& shape, const Eigen::Vector2d& p) {
  double best = HUGE_VAL;
  for (const auto& [a, b] : edges_of(shape)) best = std::min(best, segment_distance(p, a, b));
  return best;
}

// The Hausdorff distance of the two boundaries, from points every `step` along both to the other's
// points: a point of a piece's edge is on the union's boundary when a small step outwards leaves
// every other piece. Within `step` of the exact value.
double independent_hausdorff(const PolygonWithHoles& shape, const std::vector<ConvexPiece>& pieces, double step) {
  std::vector<Eigen::Vector2d> union_points;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Ring& r = pieces[i].vertices;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const Eigen::Vector2d a = r[k], b = r[(k + 1) % r.size()];
      const Eigen::Vector2d out = Eigen::Vector2d((b - a).y(), -(b - a).x()).normalized();
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
      for (int s = 0; s < n; ++s) {
        const Eigen::Vector2d p = a + (b - a) * ((s + 0.5) / n);
        bool inside = false;
        for (std::size_t j = 0; j < pieces.size() && !inside; ++j) inside = j != i && in_piece(pieces[j].vertices, p + 1e-8 * out);
        if (!inside) union_points.push_back(p);
      }
    }
  }
  std::vector<Eigen::Vector2d> shape_points;
  for (const auto& [a, b] : edges_of(shape)) {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int s = 0; s < n; ++s) shape_points.push_back(a + (b - a) * (static_cast<double>(s) / n));
  }
  const PointSet union_set(union_points);
  const PointSet shape_set(shape_points);
  double worst = 0.0;
  for (const Eigen::Vector2d& p : union_points) worst = std::max(worst, shape_set.distance(p));
  for (const Eigen::Vector2d& p : shape_points) worst = std::max(worst, union_set.distance(p));
  return worst;
}

// Every piece convex and counter-clockwise; the union covers the shape, and the shape the union,
// to within `error_m` (points on a grid that are in one and not the other lie within error_m of
// the true boundary).
void check_pieces(const PolygonWithHoles& shape, const std::vector<ConvexPiece>& pieces, double error_m) {
  for (const ConvexPiece& piece : pieces) {
    const Ring& v = piece.vertices;
    REQUIRE(v.size() >= 3);
    for (std::size_t i = 0; i < v.size(); ++i) CHECK(turn(v[(i + v.size() - 1) % v.size()], v[i], v[(i + 1) % v.size()]) > 0.0);
  }
  const BoundingBox box = bounding_box(shape.outer);
  const double cell = std::max(box.size().maxCoeff() / 100.0, 1e-4);
  int mismatches = 0;
  double worst = 0.0;
  for (double y = box.min.y() - 2 * error_m; y <= box.max.y() + 2 * error_m; y += cell) {
    for (double x = box.min.x() - 2 * error_m; x <= box.max.x() + 2 * error_m; x += cell) {
      const Eigen::Vector2d p(x, y);
      const bool covered = std::any_of(pieces.begin(), pieces.end(), [&](const ConvexPiece& c) { return in_piece(c.vertices, p, true); });
      if (covered == in_material(shape, p)) continue;
      ++mismatches;
      worst = std::max(worst, distance_to_shape_boundary(shape, p));
    }
  }
  INFO(mismatches << " grid points differ, the farthest " << worst * 1e3 << " mm from the true boundary");
  CHECK(worst <= error_m + 1e-9);
}

ObjectModel model_of(const PolygonWithHoles& shape, const CollisionOptions& options = {}) {
  ObjectParameters parameters;
  parameters.name = "shape";
  parameters.thickness_m = 0.01;
  parameters.density_kg_m3 = 1000.0;
  parameters.collision = options;
  ObjectLoad load = make_object_model(parameters, shape);
  INFO((load.errors.empty() ? std::string() : load.errors.front()));
  REQUIRE(load.model);
  return *load.model;
}

// The checks every object's collision pieces must pass; the independent measurement agrees with
// the recorded error.
void check_model(const ObjectModel& m) {
  INFO(m.name << ": " << m.exact_piece_count << " exact pieces, " << m.pieces.size() << " collision pieces, error "
              << m.collision_error_m * 1e3 << " mm, tolerance " << m.collision_tolerance_m * 1e3 << " mm");
  CHECK(m.collision_error_m <= m.collision_tolerance_m);
  CHECK(m.collision_tolerance_m <= m.collision.max_tolerance_m);
  CHECK(m.collision_within_budget == (m.pieces.size() <= static_cast<std::size_t>(m.collision.max_pieces)));
  CHECK(m.pieces.size() <= m.exact_piece_count);
  const double step = 5e-5;  // 0.05 mm: a tenth of the smallest tolerance
  const double measured = independent_hausdorff(m.shape, m.pieces, step);
  INFO("measured here: " << measured * 1e3 << " mm");
  if (m.collision_tolerance_m == 0.0) {
    CHECK(m.pieces.size() == m.exact_piece_count);
    CHECK(measured <= step);
  } else {
    CHECK(measured <= m.collision_tolerance_m + step);
    // The recorded value is an upper bound within 1/40 of the tolerance of the exact one.
    CHECK(m.collision_error_m >= measured - step);
    CHECK(m.collision_error_m <= measured + m.collision_tolerance_m / 40.0 + step);
  }
  check_pieces(m.shape, m.pieces, std::max(m.collision_error_m, 1e-9));
}

ObjectModel silhouette_model(const fs::path& image) {
  SilhouetteOptions options;
  options.longest_side_m = 0.1;  // the campaign's rule (docs/campaign.md): 10 cm, simplified at 1 px
  const SilhouetteShape traced = load_silhouette(image, options);
  INFO(image.string() << (traced.errors.empty() ? std::string() : ": " + traced.errors.front()));
  REQUIRE(traced.shape);
  ObjectModel m = model_of(*traced.shape);
  m.name = image.filename().string();
  return m;
}

}  // namespace

TEST_CASE("the boundary distance measures what it says, and can fail") {
  const PolygonWithHoles square{rectangle(0.04, 0.04), {}};
  CHECK(boundary_distance(square, {ConvexPiece{rectangle(0.04, 0.04)}}, 1e-5).hausdorff_m <= 1e-5);
  // Shifted by 1 mm: 1 mm both ways.
  const BoundaryDistance shifted = boundary_distance(square, {ConvexPiece{rectangle(0.04, 0.04, 0.001, 0.0)}}, 1e-5);
  CHECK(shifted.pieces_to_shape_m == Approx(0.001).margin(1e-5));
  CHECK(shifted.shape_to_pieces_m == Approx(0.001).margin(1e-5));
  // Two halves sharing an edge: the shared edge is inside the union, not on its boundary.
  const std::vector<ConvexPiece> halves{ConvexPiece{rectangle(0.02, 0.04, -0.01, 0.0)}, ConvexPiece{rectangle(0.02, 0.04, 0.01, 0.0)}};
  CHECK(boundary_distance(square, halves, 1e-5).hausdorff_m <= 1e-5);
  // One half missing: the other half's inner edge is 2 cm from the lost side.
  CHECK(boundary_distance(square, {halves[0]}, 1e-5).hausdorff_m == Approx(0.02).margin(1e-5));
  // A hole filled in: its boundary is 25 mm from the union's, the plate's outline.
  const PolygonWithHoles plate{rectangle(0.06, 0.06), {clockwise(rectangle(0.01, 0.01))}};
  const BoundaryDistance filled = boundary_distance(plate, {ConvexPiece{rectangle(0.06, 0.06)}}, 1e-5);
  CHECK(filled.shape_to_pieces_m == Approx(0.025).margin(1e-5));
  CHECK(filled.pieces_to_shape_m <= 1e-5);
}

TEST_CASE("Douglas–Peucker for collision keeps each ring within the tolerance and the topology") {
  const Ring circle = regular_polygon(400, 0.03);
  for (const double tolerance : {1e-4, 5e-4, 2e-3}) {
    const Ring simplified = simplify_ring(circle, tolerance);
    INFO(tolerance << " m: " << simplified.size() << " vertices");
    CHECK(simplified.size() >= 3);
    CHECK(simplified.size() < circle.size());
    // The sagitta of each chord is at most the tolerance.
    for (std::size_t i = 0; i < simplified.size(); ++i) {
      const Eigen::Vector2d middle = (simplified[i] + simplified[(i + 1) % simplified.size()]) / 2.0;
      CHECK(0.03 - middle.norm() <= tolerance + 1e-12);
    }
  }
  // A 400-gon disk with 1 mm holes 0.3-0.5 mm inside its outline: at 1 mm the chords would cut
  // into the holes, so the tolerance is lowered until the holes stay inside.
  PolygonWithHoles plate{circle, {}};
  for (int k = 0; k < 12; ++k) {
    const double angle = 2.0 * M_PI * k / 12.0 + 0.1;
    plate.holes.push_back(clockwise(rectangle(0.001, 0.001, 0.029 * std::cos(angle), 0.029 * std::sin(angle))));
  }
  REQUIRE(validate(plate).empty());
  double used = -1.0;
  const PolygonWithHoles simplified = simplify_for_collision(plate, 0.001, &used);
  INFO("used " << used * 1e3 << " mm, " << simplified.outer.size() << " outline vertices");
  CHECK(used < 0.001);
  CHECK(used > 0.0);
  CHECK(validate(simplified).empty());
  CHECK(simplified.holes.size() == 12);
  CHECK(simplified.outer.size() < circle.size());
  CHECK(boundary_distance(plate, decompose_convex(simplified).value(), 1e-5).hausdorff_m <= used + 1e-5);
}

TEST_CASE("simple shapes keep their exact pieces") {
  for (const Ring& ring : {rectangle(0.1, 0.025), regular_polygon(64, 0.02), l_shape(0.06, 0.02), star(6, 0.03, 0.015)}) {
    const ObjectModel m = model_of(PolygonWithHoles{ring, {}});
    CHECK(m.pieces.size() == m.exact_piece_count);
    CHECK(m.collision_error_m == 0.0);
    CHECK(m.collision_tolerance_m == 0.0);
    check_model(m);
  }
  // A 64-gon disk with a budget of 1 is still one piece, exactly.
  CollisionOptions one;
  one.max_pieces = 1;
  const ObjectModel disk = model_of(PolygonWithHoles{regular_polygon(64, 0.02), {}}, one);
  CHECK(disk.pieces.size() == 1);
  CHECK(disk.collision_error_m == 0.0);
}

TEST_CASE("over the budget, pieces are merged within the tolerance") {
  SECTION("a 48-gon ring (a washer) with a budget of 16") {
    CollisionOptions options;
    options.max_pieces = 16;
    const ObjectModel m = model_of(PolygonWithHoles{regular_polygon(48, 0.03), {clockwise(regular_polygon(48, 0.02))}}, options);
    CHECK(m.exact_piece_count > 16);
    CHECK(m.pieces.size() <= 16);
    CHECK(m.collision_within_budget);
    CHECK(m.collision_tolerance_m > 0.0);
    check_model(m);
  }
  SECTION("a comb of 40 teeth 1 mm apart with a budget of 8 cannot meet it within 2 mm") {
    Ring ring = comb(40);
    for (Eigen::Vector2d& p : ring) p *= 0.001;  // teeth 3 mm deep: filling a gap moves the boundary 3 mm
    CollisionOptions options;
    options.max_pieces = 8;
    const ObjectModel m = model_of(PolygonWithHoles{ring, {}}, options);
    CHECK_FALSE(m.collision_within_budget);
    CHECK(m.pieces.size() > 8);
    CHECK(m.pieces.size() <= m.exact_piece_count);
    check_model(m);
  }
  SECTION("a tolerance of 0 keeps the exact pieces, over the budget") {
    CollisionOptions options;
    options.tolerance_m = 0.0;
    options.max_pieces = 4;
    const ObjectModel m = model_of(PolygonWithHoles{star(12, 0.03, 0.015), {}}, options);
    CHECK(m.pieces.size() == m.exact_piece_count);
    CHECK_FALSE(m.collision_within_budget);
    check_model(m);
  }
}

TEST_CASE("the object library: collision pieces within the tolerance and the budget") {
  const ObjectLibrary library = load_object_library(SIM_GEOMETRY_COLLISION_OBJECTS_DIR);
  REQUIRE(library.errors.empty());
  REQUIRE(library.objects.size() >= 30);
  std::set<std::string> approximated;
  for (const ObjectModel& m : library.objects) {
    INFO(m.name);
    // gear_20's 20 teeth (5 mm deep) and 5 holes need more than 32 convex pieces within 2 mm.
    CHECK(m.collision_within_budget == (m.name != "gear_20"));
    if (m.collision_tolerance_m > 0.0) approximated.insert(m.name);
    check_model(m);
  }
  // Only those over the default budget of 32 exact pieces change, within 0.5 mm but for gear_20.
  CHECK(approximated == std::set<std::string>{"gear_12", "gear_20", "perforated_bracket", "ring_60", "washer_40"});
  for (const ObjectModel& m : library.objects) {
    INFO(m.name);
    if (approximated.count(m.name)) CHECK(m.collision_error_m <= (m.name == "gear_20" ? 0.002 : 0.0005));
  }
}

TEST_CASE("MPEG-7 silhouettes with thin parts: the error bound and the budget hold") {
  const fs::path dir = SIM_GEOMETRY_COLLISION_MPEG7_DIR;
  if (!fs::is_directory(dir)) {
    WARN("MPEG-7 silhouettes not found in " << dir << ": test skipped");
    return;
  }
  // Every octopus (thin arms), and beetles, horses, a bird, a lizard, a device, a dog, a fork and
  // a camel of 58-471 exact pieces at the campaign's size (10 cm); the set has no deer class.
  std::vector<std::string> images;
  for (int i = 1; i <= 20; ++i) images.push_back("octopus-" + std::to_string(i) + ".png");
  for (const char* name : {"beetle-1.png", "beetle-9.png", "beetle-17.png", "horse-2.png", "horse-14.png", "bird-8.png",
                           "lizzard-19.png", "device2-13.png", "dog-1.png", "fork-1.png", "camel-1.png"}) {
    images.push_back(name);
  }
  int checked = 0;
  for (const std::string& image : images) {
    const ObjectModel m = silhouette_model(dir / image);
    CHECK(m.collision_within_budget);
    CHECK(m.pieces.size() <= 32);
    check_model(m);
    ++checked;
  }
  CHECK(checked == 31);
}

TEST_CASE("MPEG-7 silhouettes over the budget at the largest tolerance say so, and stay within it") {
  const fs::path dir = SIM_GEOMETRY_COLLISION_MPEG7_DIR;
  if (!fs::is_directory(dir)) {
    WARN("MPEG-7 silhouettes not found in " << dir << ": test skipped");
    return;
  }
  // A beetle with long thin legs, and a noisy dog with 19 holes (every hole keeps its pieces).
  for (const char* image : {"beetle-15.png", "dog-7.png"}) {
    const ObjectModel m = silhouette_model(dir / image);
    CHECK_FALSE(m.collision_within_budget);
    CHECK(m.collision_tolerance_m >= m.collision.tolerance_m);  // the fewest pieces found, at whichever tolerance
    CHECK(m.pieces.size() < m.exact_piece_count / 3);
    check_model(m);
  }
}
