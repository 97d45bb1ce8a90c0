#include "agarre/sim/collision_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <set>

#include "agarre/sim/boundary_distance.hpp"
#include "agarre/sim/convex_decomposition.hpp"
#include "agarre/sim/outline_simplification.hpp"
#include "agarre/sim/polygon_ops.hpp"
#include "agarre/sim/triangulation.hpp"
#include "segment_grid.hpp"

namespace agarre::sim {

namespace {

using detail::Segment;
using detail::SegmentGrid;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// The true boundary (outline and holes, material on the left of every edge) with the queries the
// merge criterion needs.
class TrueBoundary {
 public:
  explicit TrueBoundary(const PolygonWithHoles& shape) : grid_(segments_of(shape)) {}

  const SegmentGrid& grid() const { return grid_; }

  // The distance from p to the boundary when p lies outside the material, 0 inside.
  double outside_distance(const Eigen::Vector2d& p) const {
    const detail::NearestSegment n = grid_.nearest(p);
    if (n.distance_m == 0.0) return 0.0;
    const Segment& s = grid_.segments()[n.segment];
    if (n.t > 0.0 && n.t < 1.0) return cross(s.b - s.a, p - s.a) > 0.0 ? 0.0 : n.distance_m;
    // Nearest at a vertex: the side of the sum of its two edges' outward normals (in the plane,
    // the pseudo-normal that decides the side for a point whose nearest feature is the vertex).
    const std::size_t in = n.t <= 0.0 ? previous_[n.segment] : n.segment;
    const std::size_t out = n.t <= 0.0 ? n.segment : next_[n.segment];
    const Eigen::Vector2d vertex = n.t <= 0.0 ? s.a : s.b;
    const Eigen::Vector2d normal = outward(grid_.segments()[in]) + outward(grid_.segments()[out]);
    return (p - vertex).dot(normal) < 0.0 ? 0.0 : n.distance_m;
  }

 private:
  static Eigen::Vector2d outward(const Segment& s) {
    const Eigen::Vector2d d = s.b - s.a;
    return Eigen::Vector2d(d.y(), -d.x()).normalized();
  }

  std::vector<Segment> segments_of(const PolygonWithHoles& shape) {
    std::vector<Segment> segments;
    const auto add = [&](const Ring& ring) {
      const std::size_t first = segments.size();
      for (std::size_t k = 0; k < ring.size(); ++k) {
        segments.push_back({ring[k], ring[(k + 1) % ring.size()]});
        previous_.push_back(k == 0 ? first + ring.size() - 1 : segments.size() - 2);
        next_.push_back(k + 1 == ring.size() ? first : segments.size());
      }
    };
    add(shape.outer);
    for (const Ring& hole : shape.holes) add(hole);
    return segments;
  }

  std::vector<std::size_t> previous_;
  std::vector<std::size_t> next_;
  SegmentGrid grid_;
};

// How far the convex `hull`'s boundary is from the true boundary where it matters for contact:
// the points of its edges outside the material (their distance to the boundary), and the true
// boundary it swallows (the depth of those points inside the hull). Sampled every `spacing_m`,
// plus spacing_m / 2; infinity as soon as it exceeds `limit_m`.
double hull_error(const Ring& hull, const TrueBoundary& truth, double spacing_m, double limit_m) {
  double worst = 0.0;
  const std::size_t m = hull.size();
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector2d& a = hull[k];
    const Eigen::Vector2d& b = hull[(k + 1) % m];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing_m)));
    for (int i = 0; i < n; ++i) {
      worst = std::max(worst, truth.outside_distance(a + (b - a) * (static_cast<double>(i) / n)));
      if (worst + spacing_m / 2.0 > limit_m) return kInfinity;
    }
  }
  std::vector<Eigen::Vector2d> unit_edges(m);
  for (std::size_t k = 0; k < m; ++k) unit_edges[k] = (hull[(k + 1) % m] - hull[k]).normalized();
  const auto depth = [&](const Eigen::Vector2d& p) {
    double d = kInfinity;
    for (std::size_t k = 0; k < m && d > 0.0; ++k) d = std::min(d, cross(unit_edges[k], p - hull[k]));
    return d;
  };
  const BoundingBox box = bounding_box(hull);
  bool over = false;
  truth.grid().for_each_in_box(box.min, box.max, [&](std::size_t index) {
    if (over) return;
    const Segment& s = truth.grid().segments()[index];
    const int n = std::max(1, static_cast<int>(std::ceil((s.b - s.a).norm() / spacing_m)));
    for (int i = 0; i <= n; ++i) {
      worst = std::max(worst, depth(s.a + (s.b - s.a) * (static_cast<double>(i) / n)));
      if (worst + spacing_m / 2.0 > limit_m) {
        over = true;
        return;
      }
    }
  });
  return over ? kInfinity : worst + spacing_m / 2.0;
}

// Whether two pieces share a stretch of boundary (collinear edges overlapping over a length).
bool share_an_edge(const Ring& p, const Ring& q) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& b = p[(i + 1) % p.size()];
    const Eigen::Vector2d d = b - a;
    const double length = d.norm();
    if (length == 0.0) continue;
    const double tolerance = 1e-12 + 1e-9 * length;
    for (std::size_t j = 0; j < q.size(); ++j) {
      const Eigen::Vector2d& c = q[j];
      const Eigen::Vector2d& e = q[(j + 1) % q.size()];
      if (std::abs(cross(d, c - a)) / length > tolerance || std::abs(cross(d, e - a)) / length > tolerance) continue;
      const double s0 = (c - a).dot(d) / length;
      const double s1 = (e - a).dot(d) / length;
      if (std::min(std::max(s0, s1), length) - std::max(std::min(s0, s1), 0.0) > tolerance) return true;
    }
  }
  return false;
}

Ring hull_of(const Ring& a, const Ring& b) {
  Ring points = a;
  points.insert(points.end(), b.begin(), b.end());
  return convex_hull(points);
}

// Greedy merging of neighbouring pieces into the convex hull of their union, the smallest
// hull_error first, while it is at most `limit_m`, until at most `budget` pieces remain; `frozen`
// pieces are not merged.
struct Merged {
  std::vector<ConvexPiece> pieces;
  std::vector<std::vector<std::size_t>> members;  // the input pieces in each
};

Merged merge_within(const std::vector<ConvexPiece>& pieces, const std::vector<bool>& frozen, const TrueBoundary& truth,
                    double limit_m, double spacing_m, std::size_t budget) {
  struct Group {
    Ring hull;
    std::vector<std::size_t> members;
    std::set<std::size_t> neighbours;
    int version = 0;
    bool alive = true;
  };
  std::vector<Group> groups(pieces.size());
  std::vector<BoundingBox> boxes;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    groups[i].hull = pieces[i].vertices;
    groups[i].members = {i};
    boxes.push_back(bounding_box(pieces[i].vertices));
  }
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (std::size_t j = i + 1; j < pieces.size(); ++j) {
      const double slack = 1e-9;
      if (boxes[i].min.x() > boxes[j].max.x() + slack || boxes[j].min.x() > boxes[i].max.x() + slack ||
          boxes[i].min.y() > boxes[j].max.y() + slack || boxes[j].min.y() > boxes[i].max.y() + slack)
        continue;
      if (!frozen[i] && !frozen[j] && share_an_edge(pieces[i].vertices, pieces[j].vertices)) {
        groups[i].neighbours.insert(j);
        groups[j].neighbours.insert(i);
      }
    }
  }
  struct Candidate {
    double error_m;
    std::size_t a, b;
    int version_a, version_b;
    bool operator>(const Candidate& other) const { return error_m > other.error_m; }
  };
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue;
  const auto consider = [&](std::size_t a, std::size_t b) {
    const double error = hull_error(hull_of(groups[a].hull, groups[b].hull), truth, spacing_m, limit_m);
    if (error <= limit_m) queue.push({error, a, b, groups[a].version, groups[b].version});
  };
  for (std::size_t a = 0; a < groups.size(); ++a) {
    for (const std::size_t b : groups[a].neighbours) {
      if (a < b) consider(a, b);
    }
  }
  std::size_t alive = groups.size();
  while (alive > budget && !queue.empty()) {
    const Candidate c = queue.top();
    queue.pop();
    Group& a = groups[c.a];
    Group& b = groups[c.b];
    if (!a.alive || !b.alive || a.version != c.version_a || b.version != c.version_b) continue;
    a.hull = hull_of(a.hull, b.hull);
    a.members.insert(a.members.end(), b.members.begin(), b.members.end());
    ++a.version;
    b.alive = false;
    --alive;
    for (const std::size_t n : b.neighbours) {
      if (n == c.a) continue;
      a.neighbours.insert(n);
      groups[n].neighbours.erase(c.b);
      groups[n].neighbours.insert(c.a);
    }
    a.neighbours.erase(c.b);
    b.neighbours.clear();
    for (const std::size_t n : a.neighbours) consider(c.a, n);
  }
  Merged merged;
  for (Group& g : groups) {
    if (!g.alive) continue;
    merged.pieces.push_back(ConvexPiece{std::move(g.hull)});
    merged.members.push_back(std::move(g.members));
  }
  return merged;
}

struct Attempt {
  std::vector<ConvexPiece> pieces;
  double error_m = 0.0;
};

// One tolerance: simplify, decompose, merge, measure; while the measured error is over the
// tolerance, the hulls where it is are split and their pieces kept out of the merging.
// With `last` false, gives up as soon as the budget is out of reach (the first pass merges the
// most; repairs only add pieces), leaving the fewest pieces to a larger tolerance.
std::optional<Attempt> attempt(const PolygonWithHoles& shape, const std::vector<ConvexPiece>& exact_pieces,
                               const TrueBoundary& truth, double tolerance_m, std::size_t budget, bool last) {
  const PolygonWithHoles simplified = simplify_for_collision(shape, tolerance_m / 2.0);
  std::vector<ConvexPiece> base = exact_pieces;
  if (const std::optional<Triangulation> triangulation = triangulate(simplified)) {
    base = merge_into_convex_pieces(*triangulation);
  }
  const double spacing_m = tolerance_m / 20.0;  // the measurement's resolution
  // Merge, measure, and where the measured error is over the tolerance (the union of several
  // hulls can bury the true boundary deeper than any one hull does), take the hulls there apart
  // again and keep their pieces out of the next pass.
  std::vector<bool> frozen(base.size(), false);
  constexpr int kRepairs = 12;
  for (int repair = 0; repair < kRepairs; ++repair) {
    Merged merged = merge_within(base, frozen, truth, tolerance_m, tolerance_m / 4.0, budget);
    if (!last && merged.pieces.size() > budget) return std::nullopt;
    std::vector<Eigen::Vector2d> far;
    const double error = boundary_distance(shape, merged.pieces, spacing_m, tolerance_m, &far).hausdorff_m;
    if (error <= tolerance_m) return Attempt{std::move(merged.pieces), error};
    bool changed = false;
    for (std::size_t g = 0; g < merged.pieces.size(); ++g) {
      if (merged.members[g].size() < 2) continue;
      const Ring& hull = merged.pieces[g].vertices;
      const bool blamed = std::any_of(far.begin(), far.end(), [&](const Eigen::Vector2d& p) {
        for (std::size_t k = 0; k < hull.size(); ++k) {
          const Eigen::Vector2d e = (hull[(k + 1) % hull.size()] - hull[k]).normalized();
          if (cross(e, p - hull[k]) < -1e-9) return false;
        }
        return true;
      });
      if (!blamed) continue;
      for (const std::size_t m : merged.members[g]) frozen[m] = true;
      changed = true;
    }
    if (!changed) break;
  }
  // Last resort: the simplified shape's pieces, unmerged (within tolerance_m / 2 by Douglas–Peucker).
  const double error = boundary_distance(shape, base, spacing_m).hausdorff_m;
  if (error <= tolerance_m) return Attempt{base, error};
  return std::nullopt;
}

}  // namespace

std::string check_collision_options(const CollisionOptions& options) {
  if (!(options.max_tolerance_m >= 0.0 && options.max_tolerance_m <= 0.02))
    return "max_collision_tolerance_m must be in [0, 0.02] m";
  if (!(options.tolerance_m >= 0.0 && options.tolerance_m <= options.max_tolerance_m))
    return "collision_tolerance_m must be in [0, max_collision_tolerance_m] (0 keeps the exact pieces)";
  if (options.max_pieces < 1) return "max_collision_pieces must be at least 1";
  return {};
}

CollisionPieces collision_pieces(const PolygonWithHoles& shape, const std::vector<ConvexPiece>& exact_pieces,
                                 const CollisionOptions& options) {
  CollisionPieces result;
  result.exact_piece_count = exact_pieces.size();
  result.pieces = exact_pieces;
  const auto budget = static_cast<std::size_t>(std::max(1, options.max_pieces));
  result.within_budget = exact_pieces.size() <= budget;
  if (result.within_budget || !(options.tolerance_m > 0.0) || !check_collision_options(options).empty()) return result;

  const TrueBoundary truth(shape);
  double tolerance = options.tolerance_m;
  while (true) {
    const bool last = tolerance >= options.max_tolerance_m;
    if (std::optional<Attempt> found = attempt(shape, exact_pieces, truth, tolerance, budget, last)) {
      if (found->pieces.size() < result.pieces.size()) {
        result.pieces = std::move(found->pieces);
        result.error_m = found->error_m;
        result.tolerance_m = tolerance;
      }
      if (result.pieces.size() <= budget) break;
    }
    if (tolerance >= options.max_tolerance_m) break;
    tolerance = std::min(tolerance * std::sqrt(2.0), options.max_tolerance_m);
  }
  result.within_budget = result.pieces.size() <= budget;
  return result;
}

}  // namespace agarre::sim
