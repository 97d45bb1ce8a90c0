#include "agarre/sim/polygon_ops.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace agarre::sim {

double signed_area(const Ring& ring) {
  if (ring.size() < 3) return 0.0;
  // Relative to the first vertex: no cancellation for shapes far from the origin.
  const Eigen::Vector2d o = ring.front();
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) {
    const Eigen::Vector2d a = ring[i] - o;
    const Eigen::Vector2d b = ring[i + 1] - o;
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

double area(const PolygonWithHoles& shape) {
  double a = std::abs(signed_area(shape.outer));
  for (const Ring& hole : shape.holes) a -= std::abs(signed_area(hole));
  return a;
}

void normalise_orientation(PolygonWithHoles& shape) {
  if (signed_area(shape.outer) < 0.0) std::reverse(shape.outer.begin(), shape.outer.end());
  for (Ring& hole : shape.holes) {
    if (signed_area(hole) > 0.0) std::reverse(hole.begin(), hole.end());
  }
}

namespace {

double distance_to_chord(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length = ab.norm();
  if (length == 0.0) return (p - a).norm();
  return std::abs(ab.x() * (p - a).y() - ab.y() * (p - a).x()) / length;
}

}  // namespace

Ring remove_redundant_vertices(const Ring& ring, double tolerance_m) {
  Ring out;
  out.reserve(ring.size());
  for (const Eigen::Vector2d& p : ring) {
    if (out.empty() || (p - out.back()).norm() > tolerance_m) out.push_back(p);
  }
  while (out.size() > 1 && (out.front() - out.back()).norm() <= tolerance_m) out.pop_back();
  // Repeat until stable: removing one collinear vertex can make its neighbour collinear.
  bool changed = true;
  while (changed && out.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < out.size() && out.size() > 3; ++i) {
      const Eigen::Vector2d& prev = out[(i + out.size() - 1) % out.size()];
      const Eigen::Vector2d& next = out[(i + 1) % out.size()];
      // A spike (the path turning back on itself) is not collinear in the sense that matters.
      const bool forward = (out[i] - prev).dot(next - out[i]) > 0.0;
      if (forward && distance_to_chord(out[i], prev, next) <= tolerance_m) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        --i;
      }
    }
  }
  return out;
}

PolygonWithHoles remove_redundant_vertices(const PolygonWithHoles& shape, double tolerance_m) {
  PolygonWithHoles out;
  out.outer = remove_redundant_vertices(shape.outer, tolerance_m);
  for (const Ring& hole : shape.holes) out.holes.push_back(remove_redundant_vertices(hole, tolerance_m));
  return out;
}

BoundingBox bounding_box(const Ring& ring) {
  BoundingBox box;
  if (ring.empty()) return box;
  box.min = box.max = ring.front();
  for (const Eigen::Vector2d& p : ring) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  return box;
}

void translate(PolygonWithHoles& shape, const Eigen::Vector2d& offset_m) {
  for (Eigen::Vector2d& p : shape.outer) p += offset_m;
  for (Ring& hole : shape.holes) {
    for (Eigen::Vector2d& p : hole) p += offset_m;
  }
}

Ring convex_hull(const Ring& points) {
  Ring sorted = points;
  std::sort(sorted.begin(), sorted.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (sorted.size() < 3) return sorted;
  Ring hull(2 * sorted.size());
  std::size_t k = 0;
  const auto build = [&](auto begin, auto end, std::size_t floor) {
    for (auto it = begin; it != end; ++it) {
      while (k >= floor && turn(hull[k - 2], hull[k - 1], *it) <= 0.0) --k;
      hull[k++] = *it;
    }
  };
  build(sorted.begin(), sorted.end(), 2);                    // lower hull
  build(sorted.rbegin() + 1, sorted.rend(), k + 1);          // upper hull
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

double minimum_width(const Ring& ring) {
  const Ring hull = convex_hull(ring);
  if (hull.size() < 3) return 0.0;
  // The minimum width is reached with one side of the hull on a supporting line.
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d edge = (hull[(i + 1) % hull.size()] - a).normalized();
    double widest = 0.0;
    for (const Eigen::Vector2d& p : hull) widest = std::max(widest, std::abs(edge.x() * (p - a).y() - edge.y() * (p - a).x()));
    best = std::min(best, widest);
  }
  return best;
}

}  // namespace agarre::sim
