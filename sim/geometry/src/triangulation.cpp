#include "agarre/sim/triangulation.hpp"

#include <optional>

#include "hole_bridging.hpp"
#include "segment_tests.hpp"

namespace agarre::sim {

std::vector<std::uint32_t> ring_offsets(const PolygonWithHoles& shape) {
  std::vector<std::uint32_t> offsets{0, static_cast<std::uint32_t>(shape.outer.size())};
  for (const Ring& hole : shape.holes) offsets.push_back(offsets.back() + static_cast<std::uint32_t>(hole.size()));
  return offsets;
}

namespace {

using detail::orientation;
using Index = std::uint32_t;

// The bridged ring as a circular doubly linked list, clipped one ear at a time.
class EarClipper {
 public:
  EarClipper(const std::vector<Eigen::Vector2d>& points, const std::vector<Index>& ring)
      : points_(points), vertex_(ring), prev_(ring.size()), next_(ring.size()), alive_(ring.size()) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      prev_[i] = (i + ring.size() - 1) % ring.size();
      next_[i] = (i + 1) % ring.size();
    }
  }

  bool run(std::vector<std::array<Index, 3>>& triangles) {
    std::size_t current = 0;
    std::size_t misses = 0;  // consecutive nodes that were not ears
    while (alive_ > 3) {
      if (is_ear(current)) {
        triangles.push_back({vertex_[prev_[current]], vertex_[current], vertex_[next_[current]]});
        current = remove(current);
        misses = 0;
      } else if (++misses > alive_) {
        // No ear in a whole turn: only a straight (zero-area) vertex can be left out harmlessly.
        const std::optional<std::size_t> flat = find_flat();
        if (!flat) return false;
        current = remove(*flat);
        misses = 0;
      } else {
        current = next_[current];
      }
    }
    const std::size_t a = prev_[current];
    const std::size_t c = next_[current];
    if (orientation(at(a), at(current), at(c)) > 0) triangles.push_back({vertex_[a], vertex_[current], vertex_[c]});
    return true;
  }

 private:
  const Eigen::Vector2d& at(std::size_t node) const { return points_[vertex_[node]]; }

  bool is_ear(std::size_t b) const {
    const std::size_t a = prev_[b];
    const std::size_t c = next_[b];
    if (orientation(at(a), at(b), at(c)) <= 0) return false;
    // Only a non-convex vertex can lie in a convex vertex's triangle without another one there.
    for (std::size_t p = next_[c]; p != a; p = next_[p]) {
      const Index v = vertex_[p];
      if (v == vertex_[a] || v == vertex_[b] || v == vertex_[c]) continue;  // a bridge end's copy
      if (orientation(at(prev_[p]), at(p), at(next_[p])) > 0) continue;
      const Eigen::Vector2d& q = at(p);
      if (orientation(at(a), at(b), q) >= 0 && orientation(at(b), at(c), q) >= 0 && orientation(at(c), at(a), q) >= 0)
        return false;
    }
    return true;
  }

  std::optional<std::size_t> find_flat() const {
    for (std::size_t i = 0; i < vertex_.size(); ++i) {
      if (!removed(i) && orientation(at(prev_[i]), at(i), at(next_[i])) == 0) return i;
    }
    return std::nullopt;
  }

  bool removed(std::size_t node) const { return next_[node] == kRemoved; }

  std::size_t remove(std::size_t node) {
    const std::size_t after = next_[node];
    next_[prev_[node]] = after;
    prev_[after] = prev_[node];
    next_[node] = kRemoved;
    --alive_;
    return after;
  }

  static constexpr std::size_t kRemoved = static_cast<std::size_t>(-1);
  const std::vector<Eigen::Vector2d>& points_;
  std::vector<Index> vertex_;
  std::vector<std::size_t> prev_;
  std::vector<std::size_t> next_;
  std::size_t alive_;
};

}  // namespace

std::optional<Triangulation> triangulate(const PolygonWithHoles& shape, std::string* error) {
  Triangulation result;
  result.points = shape.outer;
  for (const Ring& hole : shape.holes) result.points.insert(result.points.end(), hole.begin(), hole.end());
  if (shape.outer.size() < 3) {
    if (error) *error = "the outline has fewer than 3 vertices";
    return std::nullopt;
  }
  const std::optional<std::vector<Index>> ring = detail::bridge_holes(shape, result.points, error);
  if (!ring) return std::nullopt;
  EarClipper clipper(result.points, *ring);
  if (!clipper.run(result.triangles)) {
    if (error) *error = "the triangulation found no ear to clip: the shape crosses itself or is not normalised";
    return std::nullopt;
  }
  return result;
}

}  // namespace agarre::sim
