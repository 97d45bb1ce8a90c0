#include "agarre/sim/polygon_validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "agarre/sim/polygon_ops.hpp"
#include "segment_tests.hpp"

namespace agarre::sim {

namespace detail {

int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double value = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  return (value > 0.0) - (value < 0.0);
}

namespace {
bool on_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}
}  // namespace

bool segments_intersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, const Eigen::Vector2d& q1,
                        const Eigen::Vector2d& q2) {
  const int o1 = orientation(p1, p2, q1);
  const int o2 = orientation(p1, p2, q2);
  const int o3 = orientation(q1, q2, p1);
  const int o4 = orientation(q1, q2, p2);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // a proper crossing
  if (o1 == 0 && on_segment(p1, p2, q1)) return true;
  if (o2 == 0 && on_segment(p1, p2, q2)) return true;
  if (o3 == 0 && on_segment(q1, q2, p1)) return true;
  if (o4 == 0 && on_segment(q1, q2, p2)) return true;
  return false;
}

bool inside_ring(const Ring& ring, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

}  // namespace detail

namespace {

using detail::segments_intersect;

std::string ring_name(std::size_t ring) {
  return ring == 0 ? std::string("the outline") : "hole " + std::to_string(ring);
}

std::string point_text(const Eigen::Vector2d& p) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%.6g, %.6g)", p.x(), p.y());
  return buffer;
}

// A ring's own problems; false if it is too broken for the tests between rings.
bool check_ring(const Ring& ring, std::size_t index, double min_edge_m, std::vector<std::string>& errors) {
  const std::string name = ring_name(index);
  if (ring.size() < 3) {
    errors.push_back(name + " has " + std::to_string(ring.size()) + " vertices, at least 3 are needed");
    return false;
  }
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (!ring[i].allFinite()) {
      errors.push_back(name + ": vertex " + std::to_string(i + 1) + " is not a finite number");
      return false;
    }
  }
  const std::size_t before = errors.size();
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = ring[i];
    const Eigen::Vector2d& b = ring[(i + 1) % n];
    if ((b - a).norm() < min_edge_m) {
      errors.push_back(name + ": the edge from vertex " + std::to_string(i + 1) + " " + point_text(a) +
                       " is shorter than " + std::to_string(min_edge_m) + " m (a repeated vertex?)");
    }
  }
  if (errors.size() > before) return false;
  // Adjacent edges may only share their common vertex: a spike folds back onto its own edge.
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& prev = ring[(i + n - 1) % n];
    const Eigen::Vector2d& next = ring[(i + 1) % n];
    if (detail::orientation(prev, ring[i], next) == 0 && (ring[i] - prev).dot(next - ring[i]) < 0.0) {
      errors.push_back(name + ": the boundary turns back on itself at vertex " + std::to_string(i + 1) + " " +
                       point_text(ring[i]));
    }
  }
  int reported = 0;
  for (std::size_t i = 0; i < n && reported < 3; ++i) {
    for (std::size_t j = i + 2; j < n && reported < 3; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segments_intersect(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n])) {
        errors.push_back(name + " crosses or touches itself: edges from vertex " + std::to_string(i + 1) + " " +
                         point_text(ring[i]) + " and vertex " + std::to_string(j + 1) + " " + point_text(ring[j]));
        ++reported;
      }
    }
  }
  if (errors.size() > before) return false;
  if (std::abs(signed_area(ring)) <= min_edge_m * min_edge_m) {
    errors.push_back(name + " has no area");
    return false;
  }
  return true;
}

bool rings_touch(const Ring& a, const Ring& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (segments_intersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::string> validate(const PolygonWithHoles& shape, double min_edge_m) {
  std::vector<std::string> errors;
  std::vector<const Ring*> rings{&shape.outer};
  for (const Ring& hole : shape.holes) rings.push_back(&hole);
  std::vector<bool> sound(rings.size());
  for (std::size_t r = 0; r < rings.size(); ++r) sound[r] = check_ring(*rings[r], r, min_edge_m, errors);

  for (std::size_t h = 1; h < rings.size(); ++h) {
    if (!sound[0] || !sound[h]) continue;
    if (rings_touch(shape.outer, *rings[h])) {
      errors.push_back(ring_name(h) + " crosses or touches the outline: holes must be strictly inside");
    } else if (!detail::inside_ring(shape.outer, rings[h]->front())) {
      errors.push_back(ring_name(h) + " is outside the outline");
    }
  }
  for (std::size_t h = 1; h < rings.size(); ++h) {
    for (std::size_t k = h + 1; k < rings.size(); ++k) {
      if (!sound[h] || !sound[k]) continue;
      if (rings_touch(*rings[h], *rings[k])) {
        errors.push_back(ring_name(h) + " and " + ring_name(k) + " cross or touch: holes must be disjoint");
      } else if (detail::inside_ring(*rings[h], rings[k]->front()) || detail::inside_ring(*rings[k], rings[h]->front())) {
        errors.push_back("one of " + ring_name(h) + " and " + ring_name(k) + " is inside the other: holes must be disjoint");
      }
    }
  }
  if (errors.empty() && area(shape) <= 0.0) errors.push_back("the holes leave no material");
  return errors;
}

}  // namespace agarre::sim
