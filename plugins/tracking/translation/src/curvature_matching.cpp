#include "agarre/tracking/curvature_matching.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "agarre/grasp/curvature.hpp"

namespace agarre::tracking {

namespace {

int wrap(int i, int n) { return ((i % n) + n) % n; }

double wrap(double x, int n) {
  const double r = std::fmod(x, static_cast<double>(n));
  return r < 0.0 ? r + n : r;
}

// Vertex of the parabola through (-1, l), (0, c), (1, r), as an offset in [-0.5, 0.5].
double parabola_offset(double l, double c, double r) {
  const double denominator = l - 2.0 * c + r;
  if (std::abs(denominator) < 1e-12) return 0.0;
  return std::clamp(0.5 * (l - r) / denominator, -0.5, 0.5);
}

}  // namespace

void resample_closed(std::span<const cv::Point2d> polygon, int count, std::vector<cv::Point2d>& out) {
  out.resize(static_cast<std::size_t>(count));
  const std::size_t n = polygon.size();
  const double length = vision::closed_length(polygon);
  const double step = length / count;
  std::size_t segment = 0;
  double segment_start = 0.0;  // arc length at polygon[segment]
  for (int j = 0; j < count; ++j) {
    const double s = j * step;
    double segment_length = cv::norm(polygon[(segment + 1) % n] - polygon[segment]);
    while (segment_start + segment_length < s && segment + 1 < n) {
      segment_start += segment_length;
      ++segment;
      segment_length = cv::norm(polygon[(segment + 1) % n] - polygon[segment]);
    }
    const double t = segment_length > 0.0 ? std::clamp((s - segment_start) / segment_length, 0.0, 1.0) : 0.0;
    out[static_cast<std::size_t>(j)] = polygon[segment] + t * (polygon[(segment + 1) % n] - polygon[segment]);
  }
}

void turning_function(std::span<const cv::Point2d> samples, int k, vision::Contour& scratch, std::vector<double>& out) {
  scratch.points.assign(samples.begin(), samples.end());
  const int n = scratch.point_count();
  out.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const grasp::PointGeometry g = grasp::point_geometry(scratch, i, k, grasp::CurvatureMeasure::k_torsion);
    out[static_cast<std::size_t>(i)] = g.valid ? 180.0 - g.angle_deg : 0.0;
  }
}

std::vector<double> cyclic_peaks(std::span<const double> values, int count, int radius, double min_value) {
  const int n = static_cast<int>(values.size());
  std::vector<int> order(values.size());
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] > values[b]; });
  std::vector<int> chosen;
  for (int i : order) {
    if (static_cast<int>(chosen.size()) == count || values[i] < min_value) break;
    const bool isolated = std::none_of(chosen.begin(), chosen.end(), [&](int c) {
      const int d = std::abs(i - c);
      return std::min(d, n - d) <= radius;
    });
    if (isolated) chosen.push_back(i);
  }
  std::vector<double> peaks;
  for (int i : chosen)
    peaks.push_back(i + parabola_offset(values[wrap(i - 1, n)], values[i], values[wrap(i + 1, n)]));
  return peaks;
}

std::vector<int> cyclic_alignments(std::span<const double> a, std::span<const double> b, double tie_ratio) {
  const int n = static_cast<int>(a.size());
  std::vector<double> cost(a.size());
  for (int s = 0; s < n; ++s) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double d = a[i] - b[(i + s) % n];
      sum += d * d;
    }
    cost[static_cast<std::size_t>(s)] = sum;
  }
  const double best = *std::min_element(cost.begin(), cost.end());
  std::vector<int> shifts;
  for (int s = 0; s < n; ++s) {
    const double c = cost[static_cast<std::size_t>(s)];
    if (c <= best * tie_ratio + 1e-9 && c <= cost[wrap(s - 1, n)] && c < cost[wrap(s + 1, n)]) shifts.push_back(s);
  }
  std::sort(shifts.begin(), shifts.end(), [&](int x, int y) { return cost[x] < cost[y]; });
  return shifts;
}

double match_neighbourhood(std::span<const double> a, double position, std::span<const double> b, double centre,
                           int range, int half_width) {
  const int n = static_cast<int>(a.size());
  const int m = static_cast<int>(b.size());
  const int p = static_cast<int>(std::lround(position));
  const int c = static_cast<int>(std::lround(centre));
  std::vector<double> cost(static_cast<std::size_t>(2 * range + 1));
  for (int t = -range; t <= range; ++t) {
    double sum = 0.0;
    for (int j = -half_width; j <= half_width; ++j) {
      const double d = a[wrap(p + j, n)] - b[wrap(c + t + j, m)];
      sum += d * d;
    }
    cost[static_cast<std::size_t>(t + range)] = sum;
  }
  const int best = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  double offset = 0.0;
  if (best > 0 && best < 2 * range)
    offset = parabola_offset(cost[static_cast<std::size_t>(best - 1)], cost[static_cast<std::size_t>(best)],
                             cost[static_cast<std::size_t>(best + 1)]);
  // The source corner's own sub-sample offset carries over to its match.
  return wrap(c + (best - range) + offset + (position - p), m);
}

cv::Point2d point_at(std::span<const cv::Point2d> samples, double position) {
  const int n = static_cast<int>(samples.size());
  const double x = wrap(position, n);
  const int i = static_cast<int>(std::floor(x));
  const double t = x - i;
  return samples[wrap(i, n)] * (1.0 - t) + samples[wrap(i + 1, n)] * t;
}

}  // namespace agarre::tracking
