// Indexing of a contour by location and by reference points (thesis §4.5).
#include "agarre/vision/contour.hpp"

#include <algorithm>
#include <cmath>

namespace agarre::vision {

const cv::Point2d& Contour::reference_point(int ref) const {
  return points[static_cast<std::size_t>(reference_indices[static_cast<std::size_t>(ref)])];
}

int Contour::reference_span(int ref) const {
  const auto refs = static_cast<int>(reference_indices.size());
  const int here = reference_indices[static_cast<std::size_t>(ref)];
  if (ref + 1 < refs) return reference_indices[static_cast<std::size_t>(ref) + 1] - here;
  // The last reference point reaches round the end of the list to the first one.
  return point_count() - here + reference_indices.front();
}

std::optional<ReferencePosition> to_reference_position(const Contour& contour, int point) {
  if (point < 0 || point >= contour.point_count() || contour.reference_indices.empty()) {
    return std::nullopt;
  }
  const auto& refs = contour.reference_indices;
  const auto after = std::upper_bound(refs.begin(), refs.end(), point);
  if (after == refs.begin()) {  // before the first reference point: belongs to the last one
    const int last = contour.reference_count() - 1;
    return ReferencePosition{last, point + contour.point_count() - refs.back()};
  }
  const auto ref = static_cast<int>(after - refs.begin()) - 1;
  return ReferencePosition{ref, point - refs[static_cast<std::size_t>(ref)]};
}

std::optional<int> to_point_index(const Contour& contour, ReferencePosition position) {
  if (position.ref < 0 || position.ref >= contour.reference_count() || position.interp < 0 ||
      position.interp >= contour.reference_span(position.ref)) {
    return std::nullopt;
  }
  const int point = contour.reference_indices[static_cast<std::size_t>(position.ref)] + position.interp;
  return point % contour.point_count();
}

void set_m_samples(Contour& contour, int m) {
  contour.reference_indices.clear();  // keeps the capacity: no allocation in steady state
  for (int p = 0; p < contour.point_count(); p += m) contour.reference_indices.push_back(p);
}

bool has_valid_references(const Contour& contour) {
  const auto& refs = contour.reference_indices;
  if (refs.empty()) return contour.points.empty();
  if (refs.front() < 0 || refs.back() >= contour.point_count()) return false;
  return std::adjacent_find(refs.begin(), refs.end(), [](int a, int b) { return a >= b; }) == refs.end();
}

namespace {
template <typename Point>
double shoelace(std::span<const Point> polygon) {
  const std::size_t n = polygon.size();
  double twice = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % n];
    twice += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
  }
  return 0.5 * twice;
}
}  // namespace

double signed_area(std::span<const cv::Point2d> polygon) { return shoelace(polygon); }
double signed_area(std::span<const cv::Point> polygon) { return shoelace(polygon); }

double closed_length(std::span<const cv::Point2d> polygon) {
  const std::size_t n = polygon.size();
  double length = 0.0;
  for (std::size_t i = 0; i < n; ++i) length += cv::norm(polygon[(i + 1) % n] - polygon[i]);
  return length;
}

double reference_length(const Contour& contour) {
  const int refs = contour.reference_count();
  double length = 0.0;
  for (int r = 0; r < refs; ++r) {
    length += cv::norm(contour.reference_point((r + 1) % refs) - contour.reference_point(r));
  }
  return length;
}

}  // namespace agarre::vision
