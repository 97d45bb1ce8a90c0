// Object-level conversions between location and RRP coordinates (thesis §4.5).
#include "agarre/vision/object_description.hpp"

namespace agarre::vision {

namespace {
const Contour* contour_at(const ObjectDescription& object, int c) {
  if (c < 0 || c >= static_cast<int>(object.contours.size())) return nullptr;
  return &object.contours[static_cast<std::size_t>(c)];
}
}  // namespace

std::optional<RrpCoord> to_rrp(const ObjectDescription& object, LocationCoord location) {
  const Contour* contour = contour_at(object, location.contour);
  if (contour == nullptr) return std::nullopt;
  const auto position = to_reference_position(*contour, location.point);
  if (!position) return std::nullopt;
  return RrpCoord{location.contour, position->ref, position->interp};
}

std::optional<LocationCoord> to_location(const ObjectDescription& object, RrpCoord rrp) {
  const Contour* contour = contour_at(object, rrp.contour);
  if (contour == nullptr) return std::nullopt;
  const auto point = to_point_index(*contour, {rrp.ref, rrp.interp});
  if (!point) return std::nullopt;
  return LocationCoord{rrp.contour, *point};
}

std::optional<cv::Point2d> point_at(const ObjectDescription& object, LocationCoord location) {
  const Contour* contour = contour_at(object, location.contour);
  if (contour == nullptr || location.point < 0 || location.point >= contour->point_count()) {
    return std::nullopt;
  }
  return contour->points[static_cast<std::size_t>(location.point)];
}

}  // namespace agarre::vision
