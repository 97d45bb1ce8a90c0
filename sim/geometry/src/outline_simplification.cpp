#include "agarre/sim/outline_simplification.hpp"

#include <algorithm>
#include <vector>

#include "agarre/sim/polygon_ops.hpp"
#include "agarre/sim/polygon_validation.hpp"

namespace agarre::sim {

namespace {

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Marks the vertices of the open chain ring[first..last] (indices modulo n) that Douglas–Peucker
// keeps; an explicit stack, so long contours do not recurse deeply.
void mark_chain(const Ring& ring, std::size_t first, std::size_t last, double tolerance_m, std::vector<bool>& keep) {
  const std::size_t n = ring.size();
  std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
  while (!stack.empty()) {
    const auto [from, to] = stack.back();
    stack.pop_back();
    const std::size_t span = (to + n - from) % n;
    if (span < 2) continue;
    double worst = -1.0;
    std::size_t worst_index = from;
    for (std::size_t k = 1; k < span; ++k) {
      const std::size_t i = (from + k) % n;
      const double d = distance_to_segment(ring[i], ring[from], ring[to]);
      if (d > worst) {
        worst = d;
        worst_index = i;
      }
    }
    if (worst > tolerance_m) {
      keep[worst_index] = true;
      stack.push_back({from, worst_index});
      stack.push_back({worst_index, to});
    }
  }
}

}  // namespace

Ring simplify_ring(const Ring& ring, double tolerance_m) {
  const std::size_t n = ring.size();
  if (n <= 3 || !(tolerance_m > 0.0)) return ring;
  // Split the closed ring at two vertices that stay: the first and the one farthest from it.
  std::size_t far = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if ((ring[i] - ring[0]).squaredNorm() > (ring[far] - ring[0]).squaredNorm()) far = i;
  }
  std::vector<bool> keep(n, false);
  keep[0] = keep[far] = true;
  mark_chain(ring, 0, far, tolerance_m, keep);
  mark_chain(ring, far, 0, tolerance_m, keep);
  // A ring needs three vertices: add the one farthest from the chord if only two stayed.
  if (std::count(keep.begin(), keep.end(), true) < 3) {
    double worst = -1.0;
    std::size_t worst_index = 1;
    for (std::size_t i = 0; i < n; ++i) {
      if (keep[i]) continue;
      const double d = distance_to_segment(ring[i], ring[0], ring[far]);
      if (d > worst) {
        worst = d;
        worst_index = i;
      }
    }
    keep[worst_index] = true;
  }
  Ring out;
  for (std::size_t i = 0; i < n; ++i) {
    if (keep[i]) out.push_back(ring[i]);
  }
  return out;
}

namespace {

// The ring alone is simple and keeps its orientation.
bool sound_ring(const Ring& ring, bool counter_clockwise) {
  PolygonWithHoles alone;
  alone.outer = ring;
  const double a = signed_area(ring);
  return validate(alone).empty() && (counter_clockwise ? a > 0.0 : a < 0.0);
}

}  // namespace

PolygonWithHoles simplify_for_collision(const PolygonWithHoles& shape, double tolerance_m, double* used_tolerance_m) {
  constexpr int kHalvings = 6;
  // Each ring at the largest tolerance (tolerance_m, halved up to kHalvings times) that keeps it
  // simple; 0 (the exact ring) if none does.
  std::vector<const Ring*> rings{&shape.outer};
  for (const Ring& hole : shape.holes) rings.push_back(&hole);
  std::vector<double> ring_tolerance(rings.size(), 0.0);
  for (std::size_t r = 0; r < rings.size(); ++r) {
    double tolerance = tolerance_m;
    for (int attempt = 0; attempt <= kHalvings && tolerance > 0.0; ++attempt, tolerance /= 2.0) {
      if (sound_ring(remove_redundant_vertices(simplify_ring(*rings[r], tolerance)), r == 0)) {
        ring_tolerance[r] = tolerance;
        break;
      }
    }
  }
  // Then the rings together: holes inside the outline and apart. If not, every ring's tolerance
  // is capped lower, and last the exact shape is returned.
  double cap = tolerance_m;
  for (int attempt = 0; attempt <= kHalvings && cap > 0.0; ++attempt, cap /= 2.0) {
    PolygonWithHoles simplified;
    double used = 0.0;
    for (std::size_t r = 0; r < rings.size(); ++r) {
      const double tolerance = std::min(ring_tolerance[r], cap);
      used = std::max(used, tolerance);
      Ring ring = remove_redundant_vertices(tolerance > 0.0 ? simplify_ring(*rings[r], tolerance) : *rings[r]);
      (r == 0 ? simplified.outer : simplified.holes.emplace_back()) = std::move(ring);
    }
    bool same = validate(simplified).empty() && signed_area(simplified.outer) > 0.0;
    for (const Ring& hole : simplified.holes) same = same && signed_area(hole) < 0.0;
    if (same) {
      if (used_tolerance_m) *used_tolerance_m = used;
      return simplified;
    }
  }
  if (used_tolerance_m) *used_tolerance_m = 0.0;
  return shape;
}

}  // namespace agarre::sim
