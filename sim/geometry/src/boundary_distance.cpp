#include "agarre/sim/boundary_distance.hpp"

#include <algorithm>
#include <cmath>

#include "agarre/sim/polygon_ops.hpp"
#include "segment_grid.hpp"

namespace agarre::sim {

namespace {

using detail::Segment;

struct Box {
  Eigen::Vector2d lo;
  Eigen::Vector2d hi;
};

Box box_of(const Ring& ring) {
  const BoundingBox b = bounding_box(ring);
  return {b.min, b.max};
}

bool boxes_meet(const Box& a, const Box& b, double slack) {
  return a.lo.x() <= b.hi.x() + slack && b.lo.x() <= a.hi.x() + slack && a.lo.y() <= b.hi.y() + slack &&
         b.lo.y() <= a.hi.y() + slack;
}

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// The parameters [t0, t1] of a + t (b - a), t in [0, 1], inside the closed convex counter-clockwise
// polygon (Cyrus–Beck); false when the segment misses it.
bool clip_to_convex(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Ring& polygon, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& v = polygon[k];
    const Eigen::Vector2d e = polygon[(k + 1) % polygon.size()] - v;
    const double f0 = cross(e, a - v);  // >= 0 inside
    const double slope = cross(e, d);
    if (slope == 0.0) {
      if (f0 < 0.0) return false;
      continue;
    }
    const double t = -f0 / slope;
    if (slope > 0.0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

bool strictly_inside_convex(const Ring& polygon, const Eigen::Vector2d& p) {
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& v = polygon[k];
    if (cross(polygon[(k + 1) % polygon.size()] - v, p - v) <= 0.0) return false;
  }
  return true;
}

// The boundary of the union of the pieces: the parts of their edges that have the union on one
// side only.
std::vector<Segment> union_boundary(const std::vector<ConvexPiece>& pieces) {
  std::vector<Box> boxes;
  for (const ConvexPiece& piece : pieces) boxes.push_back(box_of(piece.vertices));
  std::vector<Segment> boundary;
  std::vector<double> cuts;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Ring& ring = pieces[i].vertices;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Eigen::Vector2d& a = ring[k];
      const Eigen::Vector2d& b = ring[(k + 1) % ring.size()];
      const double length = (b - a).norm();
      if (length == 0.0) continue;
      const Eigen::Vector2d outward = Eigen::Vector2d((b - a).y(), -(b - a).x()) / length;
      const Box edge_box{a.cwiseMin(b), a.cwiseMax(b)};
      std::vector<std::size_t> near;
      cuts.assign({0.0, 1.0});
      for (std::size_t j = 0; j < pieces.size(); ++j) {
        if (j == i || !boxes_meet(edge_box, boxes[j], 1e-9)) continue;
        near.push_back(j);
        double t0 = 0.0, t1 = 0.0;
        if (clip_to_convex(a, b, pieces[j].vertices, t0, t1)) {
          cuts.push_back(t0);
          cuts.push_back(t1);
        }
      }
      std::sort(cuts.begin(), cuts.end());
      // A short step off the edge, outwards: covered by another piece means inside the union
      // (coincident edges of neighbours, or an edge inside another piece).
      const double step = 1e-9 + 1e-7 * length;
      for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
        if (cuts[c + 1] - cuts[c] <= 1e-12) continue;
        const Eigen::Vector2d middle = a + (b - a) * (0.5 * (cuts[c] + cuts[c + 1]));
        const Eigen::Vector2d probe = middle + outward * step;
        const bool covered = std::any_of(near.begin(), near.end(),
                                         [&](std::size_t j) { return strictly_inside_convex(pieces[j].vertices, probe); });
        if (!covered) boundary.push_back({a + (b - a) * cuts[c], a + (b - a) * cuts[c + 1]});
      }
    }
  }
  return boundary;
}

std::vector<Segment> shape_boundary(const PolygonWithHoles& shape) {
  std::vector<Segment> boundary;
  const auto add = [&](const Ring& ring) {
    for (std::size_t k = 0; k < ring.size(); ++k) boundary.push_back({ring[k], ring[(k + 1) % ring.size()]});
  };
  add(shape.outer);
  for (const Ring& hole : shape.holes) add(hole);
  return boundary;
}

// The largest distance from sample points along `from` to `to`.
double directed_distance(const std::vector<Segment>& from, const detail::SegmentGrid& to, double spacing_m, double beyond_m,
                         std::vector<Eigen::Vector2d>* far_points) {
  double worst = 0.0;
  for (const Segment& s : from) {
    const double length = (s.b - s.a).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(length / spacing_m)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = s.a + (s.b - s.a) * (static_cast<double>(k) / n);
      const double d = to.nearest(p).distance_m;
      worst = std::max(worst, d);
      if (far_points && d > beyond_m) far_points->push_back(p);
    }
  }
  return worst;
}

std::vector<Eigen::Vector2d> endpoints(const std::vector<Segment>& segments) {
  std::vector<Eigen::Vector2d> points;
  for (const Segment& s : segments) {
    points.push_back(s.a);
    points.push_back(s.b);
  }
  return points;
}

}  // namespace

BoundaryDistance boundary_distance(const PolygonWithHoles& shape, const std::vector<ConvexPiece>& pieces, double spacing_m,
                                   double beyond_m, std::vector<Eigen::Vector2d>* far_points) {
  BoundaryDistance result;
  const std::vector<Segment> truth = shape_boundary(shape);
  const std::vector<Segment> collision = union_boundary(pieces);
  if (truth.empty() || collision.empty() || !(spacing_m > 0.0)) {
    result.pieces_to_shape_m = result.shape_to_pieces_m = result.hausdorff_m = HUGE_VAL;
    return result;
  }
  const detail::SegmentGrid truth_grid(truth, endpoints(collision));
  const detail::SegmentGrid collision_grid(collision, endpoints(truth));
  // A sample within spacing_m / 2 of beyond_m may hide a point beyond it.
  const double report = beyond_m - spacing_m / 2.0;
  result.pieces_to_shape_m = directed_distance(collision, truth_grid, spacing_m, report, far_points) + spacing_m / 2.0;
  result.shape_to_pieces_m = directed_distance(truth, collision_grid, spacing_m, report, far_points) + spacing_m / 2.0;
  result.hausdorff_m = std::max(result.pieces_to_shape_m, result.shape_to_pieces_m);
  return result;
}

}  // namespace agarre::sim
