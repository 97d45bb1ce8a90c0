#include "hole_bridging.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

#include "agarre/sim/triangulation.hpp"
#include "segment_tests.hpp"

namespace agarre::sim::detail {

namespace {

using Index = std::uint32_t;

// Whether `p` is inside the angle the ring's interior makes at position k (the ring is CCW).
bool in_wedge(const std::vector<Eigen::Vector2d>& points, const std::vector<Index>& ring, std::size_t k,
              const Eigen::Vector2d& p) {
  const std::size_t n = ring.size();
  const Eigen::Vector2d& prev = points[ring[(k + n - 1) % n]];
  const Eigen::Vector2d& v = points[ring[k]];
  const Eigen::Vector2d& next = points[ring[(k + 1) % n]];
  const bool left_of_in = orientation(prev, v, p) > 0;
  const bool left_of_out = orientation(v, next, p) > 0;
  return orientation(prev, v, next) >= 0 ? (left_of_in && left_of_out) : (left_of_in || left_of_out);
}

// Among the ring positions holding vertex `index`, the one whose interior angle sees `from`.
std::size_t visible_copy(const std::vector<Eigen::Vector2d>& points, const std::vector<Index>& ring, std::size_t first,
                         const Eigen::Vector2d& from) {
  for (std::size_t k = 0; k < ring.size(); ++k) {
    if (ring[k] == ring[first] && in_wedge(points, ring, k, from)) return k;
  }
  return first;
}

bool in_triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& p) {
  return orientation(a, b, p) >= 0 && orientation(b, c, p) >= 0 && orientation(c, a, p) >= 0;
}

// The ring position a bridge from `m` can reach, or nothing if the ray from m along +x meets no edge.
std::optional<std::size_t> bridge_target(const std::vector<Eigen::Vector2d>& points, const std::vector<Index>& ring,
                                         const Eigen::Vector2d& m) {
  const std::size_t n = ring.size();
  double best_x = std::numeric_limits<double>::infinity();
  std::optional<std::size_t> target;
  bool hit_vertex = false;
  Eigen::Vector2d hit = m;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = points[ring[i]];
    const Eigen::Vector2d& b = points[ring[(i + 1) % n]];
    // The material is left of every edge, so the ray leaves it through an edge going up.
    if (!(a.y() <= m.y() && b.y() >= m.y() && a.y() < b.y())) continue;
    const double x = a.x() + (m.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    if (x < m.x() || x >= best_x) continue;
    best_x = x;
    hit = {x, m.y()};
    if (a.y() == m.y() && a.x() == x) {
      target = i, hit_vertex = true;
    } else if (b.y() == m.y() && b.x() == x) {
      target = (i + 1) % n, hit_vertex = true;
    } else {
      target = a.x() > b.x() ? i : (i + 1) % n, hit_vertex = false;
    }
  }
  if (!target || hit_vertex) return target;
  // Vertices inside the triangle (m, hit, candidate) can hide the candidate: the visible one is
  // the reflex vertex there with the smallest angle to the ray.
  const Eigen::Vector2d p = points[ring[*target]];
  double best_cos = -2.0;
  double best_distance = std::numeric_limits<double>::infinity();
  std::optional<std::size_t> blocker;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d& v = points[ring[k]];
    if (ring[k] == ring[*target] || v == m) continue;
    const Eigen::Vector2d& prev = points[ring[(k + n - 1) % n]];
    const Eigen::Vector2d& next = points[ring[(k + 1) % n]];
    if (orientation(prev, v, next) > 0) continue;  // convex vertices cannot block alone
    const bool inside = hit.y() < p.y() ? in_triangle(m, hit, p, v) : in_triangle(m, p, hit, v);
    if (!inside) continue;
    const Eigen::Vector2d d = v - m;
    const double distance = d.norm();
    const double cos = d.x() / distance;
    if (cos > best_cos || (cos == best_cos && distance < best_distance)) {
      best_cos = cos, best_distance = distance, blocker = k;
    }
  }
  return blocker ? blocker : target;
}

}  // namespace

std::optional<std::vector<std::uint32_t>> bridge_holes(const PolygonWithHoles& shape,
                                                       const std::vector<Eigen::Vector2d>& points, std::string* error) {
  const std::vector<Index> offsets = ring_offsets(shape);
  std::vector<Index> ring(shape.outer.size());
  std::iota(ring.begin(), ring.end(), Index{0});

  // Rightmost hole first: the ray of a later hole cannot meet a hole that is not bridged yet.
  struct HoleStart {
    std::size_t hole;
    Index rightmost;
  };
  std::vector<HoleStart> order;
  for (std::size_t h = 0; h < shape.holes.size(); ++h) {
    Index best = offsets[h + 1];
    for (Index i = offsets[h + 1]; i < offsets[h + 2]; ++i) {
      if (points[i].x() > points[best].x() || (points[i].x() == points[best].x() && points[i].y() > points[best].y()))
        best = i;
    }
    order.push_back({h, best});
  }
  std::sort(order.begin(), order.end(), [&](const HoleStart& a, const HoleStart& b) {
    return points[a.rightmost].x() > points[b.rightmost].x() ||
           (points[a.rightmost].x() == points[b.rightmost].x() && points[a.rightmost].y() > points[b.rightmost].y());
  });

  for (const HoleStart& start : order) {
    const Eigen::Vector2d& m = points[start.rightmost];
    const std::optional<std::size_t> found = bridge_target(points, ring, m);
    if (!found) {
      if (error) *error = "hole " + std::to_string(start.hole + 1) + " cannot be joined to the outline (is it inside?)";
      return std::nullopt;
    }
    const std::size_t at = visible_copy(points, ring, *found, m);
    // ring[..at], m, the hole from m round to m, ring[at], ring[at+1..]
    std::vector<Index> insert;
    const Index first = offsets[start.hole + 1];
    const Index count = offsets[start.hole + 2] - first;
    for (Index k = 0; k <= count; ++k) insert.push_back(first + (start.rightmost - first + k) % count);
    insert.push_back(ring[at]);
    ring.insert(ring.begin() + static_cast<std::ptrdiff_t>(at) + 1, insert.begin(), insert.end());
  }
  return ring;
}

}  // namespace agarre::sim::detail
