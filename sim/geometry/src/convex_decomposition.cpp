#include "agarre/sim/convex_decomposition.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "agarre/sim/polygon_ops.hpp"
#include "segment_tests.hpp"

namespace agarre::sim {

namespace {

using detail::orientation;
using Index = std::uint32_t;
using Edge = std::pair<Index, Index>;
using Cycle = std::vector<Index>;

std::size_t position_of_edge(const Cycle& cycle, Index from, Index to) {
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    if (cycle[i] == from && cycle[(i + 1) % cycle.size()] == to) return i;
  }
  return cycle.size();
}

}  // namespace

std::vector<ConvexPiece> merge_into_convex_pieces(const Triangulation& triangulation) {
  const std::vector<Eigen::Vector2d>& points = triangulation.points;
  std::vector<Cycle> pieces;
  std::vector<bool> alive;
  std::map<Edge, std::size_t> owner;  // directed edge -> the piece that has it
  for (const auto& t : triangulation.triangles) {
    for (int k = 0; k < 3; ++k) owner[{t[k], t[(k + 1) % 3]}] = pieces.size();
    pieces.push_back({t[0], t[1], t[2]});
    alive.push_back(true);
  }
  // Diagonals: the edges two pieces share, the longest first (removing them merges the most).
  std::vector<Edge> diagonals;
  for (const auto& [edge, piece] : owner) {
    if (edge.first < edge.second && owner.count({edge.second, edge.first})) diagonals.push_back(edge);
  }
  const auto length = [&](const Edge& e) { return (points[e.first] - points[e.second]).squaredNorm(); };
  std::stable_sort(diagonals.begin(), diagonals.end(), [&](const Edge& a, const Edge& b) { return length(a) > length(b); });

  for (const Edge& diagonal : diagonals) {
    const Index u = diagonal.first;
    const Index v = diagonal.second;
    const std::size_t a = owner.at({u, v});
    const std::size_t b = owner.at({v, u});
    if (a == b) continue;
    const Cycle& pa = pieces[a];
    const Cycle& pb = pieces[b];
    const std::size_t i = position_of_edge(pa, u, v);
    const std::size_t j = position_of_edge(pb, v, u);
    if (i == pa.size() || j == pb.size()) continue;
    const Index before_u = pa[(i + pa.size() - 1) % pa.size()];
    const Index after_v = pa[(i + 2) % pa.size()];
    const Index after_u = pb[(j + 2) % pb.size()];
    const Index before_v = pb[(j + pb.size() - 1) % pb.size()];
    // The union stays convex iff both ends of the diagonal stay convex (or straight).
    if (orientation(points[before_u], points[u], points[after_u]) < 0) continue;
    if (orientation(points[before_v], points[v], points[after_v]) < 0) continue;
    Cycle merged;
    for (std::size_t k = 1; k <= pa.size(); ++k) merged.push_back(pa[(i + k) % pa.size()]);  // v ... u
    for (std::size_t k = 2; k < pb.size(); ++k) merged.push_back(pb[(j + k) % pb.size()]);   // after u ... before v
    owner.erase({u, v});
    owner.erase({v, u});
    for (std::size_t k = 0; k < pb.size(); ++k) {
      const Edge e{pb[k], pb[(k + 1) % pb.size()]};
      if (e != Edge{v, u}) owner[e] = a;
    }
    pieces[a] = std::move(merged);
    pieces[b].clear();
    alive[b] = false;
  }

  std::vector<ConvexPiece> result;
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    if (!alive[p]) continue;
    Ring ring;
    for (const Index index : pieces[p]) ring.push_back(points[index]);
    ConvexPiece piece;
    piece.vertices = remove_redundant_vertices(ring, 1e-12);
    if (piece.vertices.size() >= 3) result.push_back(std::move(piece));
  }
  return result;
}

std::optional<std::vector<ConvexPiece>> decompose_convex(const PolygonWithHoles& shape, std::string* error) {
  const std::optional<Triangulation> triangulation = triangulate(shape, error);
  if (!triangulation) return std::nullopt;
  return merge_into_convex_pieces(*triangulation);
}

}  // namespace agarre::sim
