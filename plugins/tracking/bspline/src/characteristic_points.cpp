#include "agarre/tracking/characteristic_points.hpp"

#include <algorithm>
#include <cmath>

#include "agarre/grasp/curvature.hpp"

namespace agarre::tracking {

namespace {

int wrap(int index, int n) { return ((index % n) + n) % n; }

// Strict on the left, loose on the right, so that a flat-topped extremum is found once.
bool is_extremum(const std::vector<double>& turn, int i, int half_window, double sign) {
  const int n = static_cast<int>(turn.size());
  const double value = sign * turn[i];
  for (int d = 1; d <= half_window; ++d) {
    if (sign * turn[wrap(i - d, n)] >= value) return false;
    if (sign * turn[wrap(i + d, n)] > value) return false;
  }
  return true;
}

// The flattest point strictly between two contour indices, going forward (wrapping).
int flattest_between(const std::vector<double>& turn, int from, int to) {
  const int n = static_cast<int>(turn.size());
  const int gap = wrap(to - from, n);
  int best = wrap(from + gap / 2, n);
  for (int d = 1; d < gap; ++d) {
    const int i = wrap(from + d, n);
    if (std::abs(turn[i]) < std::abs(turn[best])) best = i;
  }
  return best;
}

double sign_of(CharacteristicType type) { return type == CharacteristicType::concavity ? -1.0 : 1.0; }

// Removes the weaker of two neighbouring extrema of the same kind while the turn between them
// dips by less than min_prominence_deg below the weaker one.
void merge_shallow_extrema(const std::vector<double>& turn, double min_prominence_deg,
                           std::vector<CharacteristicPoint>& extrema) {
  const int n = static_cast<int>(turn.size());
  for (bool merged = true; merged && extrema.size() > 1;) {
    merged = false;
    for (std::size_t e = 0; e < extrema.size() && extrema.size() > 1; ++e) {
      const std::size_t next = (e + 1) % extrema.size();
      if (extrema[e].type != extrema[next].type) continue;
      const double sign = sign_of(extrema[e].type);
      const int from = extrema[e].index;
      const int gap = wrap(extrema[next].index - from, n);
      double dip = sign * turn[from];
      for (int d = 1; d < gap; ++d) dip = std::min(dip, sign * turn[wrap(from + d, n)]);
      const double weaker = std::min(sign * turn[from], sign * turn[extrema[next].index]);
      if (weaker - dip >= min_prominence_deg) continue;
      const bool drop_first = sign * turn[from] < sign * turn[extrema[next].index];
      extrema.erase(extrema.begin() + static_cast<long>(drop_first ? e : next));
      merged = true;
    }
  }
}

}  // namespace

std::vector<double> signed_turn_deg(const vision::Contour& contour, int k) {
  std::vector<grasp::PointGeometry> geometry;
  grasp::contour_geometry(contour, k, grasp::CurvatureMeasure::k_cosine, geometry);
  std::vector<double> turn(geometry.size(), 0.0);
  const int n = contour.point_count();
  for (int i = 0; i < static_cast<int>(geometry.size()); ++i) {
    if (!geometry[i].valid) continue;
    const cv::Point2d incoming = contour.points[i] - contour.points[wrap(i - k, n)];
    const cv::Point2d outgoing = contour.points[wrap(i + k, n)] - contour.points[i];
    // v down: a clockwise turn on the screen has a positive cross product.
    const double cross = incoming.x * outgoing.y - incoming.y * outgoing.x;
    turn[i] = (cross >= 0.0 ? 1.0 : -1.0) * (180.0 - geometry[i].angle_deg);
  }
  return turn;
}

int k_for(int point_count, const CharacteristicParams& params) {
  return std::max(2, static_cast<int>(std::lround(params.k_fraction * point_count)));
}

std::vector<CharacteristicPoint> characteristic_points(const vision::Contour& contour,
                                                       const CharacteristicParams& params) {
  const int k = k_for(contour.point_count(), params);
  const std::vector<double> turn = signed_turn_deg(contour, k);
  std::vector<CharacteristicPoint> extrema;
  const int half_window = std::max(1, k / 2);
  for (int i = 0; i < static_cast<int>(turn.size()); ++i) {
    if (turn[i] >= params.min_turn_deg && is_extremum(turn, i, half_window, +1.0))
      extrema.push_back({i, CharacteristicType::convexity});
    else if (turn[i] <= -params.min_turn_deg && is_extremum(turn, i, half_window, -1.0))
      extrema.push_back({i, CharacteristicType::concavity});
  }
  merge_shallow_extrema(turn, params.min_prominence_deg, extrema);
  std::vector<CharacteristicPoint> points;
  const std::size_t count = extrema.size();
  for (std::size_t e = 0; e < count; ++e) {
    points.push_back(extrema[e]);
    const CharacteristicPoint& next = extrema[(e + 1) % count];
    if (count > 1 && next.type != extrema[e].type)
      points.push_back({flattest_between(turn, extrema[e].index, next.index), CharacteristicType::inflexion});
  }
  // The inflexion after the last extremum may lie before the first one: keep contour order.
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  return points;
}

std::vector<CharacteristicPoint> select_knots(const std::vector<CharacteristicPoint>& points) {
  const int n = static_cast<int>(points.size());
  const auto is_concavity = [&](int i) { return points[wrap(i, n)].type == CharacteristicType::concavity; };
  std::vector<CharacteristicPoint> knots;
  for (int i = 0; i < n; ++i) {
    const bool lone_concavity = is_concavity(i) && !is_concavity(i - 1) && !is_concavity(i + 1);
    if (!lone_concavity || n == 1) knots.push_back(points[i]);
  }
  return knots;
}

}  // namespace agarre::tracking
