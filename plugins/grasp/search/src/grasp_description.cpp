#include "agarre/grasp/grasp_description.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "agarre/grasp/curvature.hpp"

namespace agarre::grasp {

namespace {

// Below this |sin| between the grasp line and Imin, their crossing is taken on Imax instead
// (0.06 deg): the crossing would be thousands of object sizes away.
constexpr double parallel_sine = 1e-3;

double cross(cv::Point2d a, cv::Point2d b) { return a.x * b.y - a.y * b.x; }

// The grasp type from the contour normals at the two points; nullopt when undefined.
std::optional<GraspType> type_at(const vision::ObjectDescription& object, const GripperModel& gripper,
                                 vision::LocationCoord first, vision::LocationCoord second) {
  const int k = k_from_finger_width(gripper.finger_width_px);
  const vision::Contour& c1 = object.contours[first.contour];
  const vision::Contour& c2 = object.contours[second.contour];
  if (c1.point_count() < min_points_for_k(k) || c2.point_count() < min_points_for_k(k)) return std::nullopt;
  const PointGeometry g1 = point_geometry(c1, first.point, k, CurvatureMeasure::k_torsion);
  const PointGeometry g2 = point_geometry(c2, second.point, k, CurvatureMeasure::k_torsion);
  if (!g1.valid || !g2.valid) return std::nullopt;
  const cv::Point2d line = c2.points[second.point] - c1.points[first.point];
  return g1.inward_normal.dot(line) - g2.inward_normal.dot(line) >= 0.0 ? GraspType::squeezing
                                                                         : GraspType::expansion;
}

}  // namespace

std::optional<RelativeLocation> relative_location(const ObjectFrame& frame, cv::Point2d p1, cv::Point2d p2) {
  const cv::Point2d line = p2 - p1;
  const double length = std::hypot(line.x, line.y);
  if (!(length > 1e-9)) return std::nullopt;
  const cv::Point2d d = line / length;
  RelativeLocation r;
  r.angle_w_imin_deg = std::atan2(cross(frame.min_axis, d), frame.min_axis.dot(d)) * 180.0 / std::numbers::pi;
  r.crosses_max_axis = std::abs(cross(frame.min_axis, d)) < parallel_sine;
  const cv::Point2d axis = r.crosses_max_axis ? frame.max_axis : frame.min_axis;
  // p1 + t d = centroid + s axis  =>  s = cross(p1 - centroid, d) / cross(axis, d).
  const double s = cross(p1 - frame.centroid, d) / cross(axis, d);
  const cv::Point2d crossing = frame.centroid + s * axis;
  r.dist_c = s / frame.scale_px;
  r.dist_gp1 = (p1 - crossing).dot(d) / frame.scale_px;
  r.dist_gp2 = (p2 - crossing).dot(d) / frame.scale_px;
  return r;
}

std::pair<cv::Point2d, cv::Point2d> points_of(const ObjectFrame& frame, const RelativeLocation& relative) {
  const double angle = relative.angle_w_imin_deg * std::numbers::pi / 180.0;
  const cv::Point2d d = std::cos(angle) * frame.min_axis + std::sin(angle) * frame.max_axis;
  const cv::Point2d axis = relative.crosses_max_axis ? frame.max_axis : frame.min_axis;
  const cv::Point2d crossing = frame.centroid + relative.dist_c * frame.scale_px * axis;
  return {crossing + relative.dist_gp1 * frame.scale_px * d, crossing + relative.dist_gp2 * frame.scale_px * d};
}

std::optional<vision::LocationCoord> nearest_contour_point(const vision::ObjectDescription& object, cv::Point2d point) {
  std::optional<vision::LocationCoord> nearest;
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < static_cast<int>(object.contours.size()); ++c) {
    const auto& points = object.contours[c].points;
    for (int p = 0; p < static_cast<int>(points.size()); ++p) {
      const cv::Point2d delta = points[p] - point;
      const double d2 = delta.dot(delta);
      if (d2 < best) {
        best = d2;
        nearest = vision::LocationCoord{c, p};
      }
    }
  }
  return nearest;
}

GraspDescription::GraspDescription(vision::ObjectDescription object, GripperModel gripper)
    : object_(std::move(object)), gripper_(gripper) {
  if (!object_.contours.empty()) frame_ = object_frame(object_);
}

std::optional<GraspDescription> GraspDescription::from_location(vision::ObjectDescription object, GripperModel gripper,
                                                                vision::LocationCoord first,
                                                                vision::LocationCoord second) {
  GraspDescription grasp(std::move(object), gripper);
  if (!grasp.update_from_location(first, second)) return std::nullopt;
  return grasp;
}

std::optional<GraspDescription> GraspDescription::from_rrp(vision::ObjectDescription object, GripperModel gripper,
                                                           vision::RrpCoord first, vision::RrpCoord second) {
  GraspDescription grasp(std::move(object), gripper);
  if (!grasp.set_rrp(first, second)) return std::nullopt;
  return grasp;
}

std::optional<GraspDescription> GraspDescription::from_relative(vision::ObjectDescription object, GripperModel gripper,
                                                                const RelativeLocation& relative) {
  GraspDescription grasp(std::move(object), gripper);
  if (!grasp.set_relative(relative)) return std::nullopt;
  return grasp;
}

bool GraspDescription::set_location(vision::LocationCoord first, vision::LocationCoord second) {
  return update_from_location(first, second);
}

bool GraspDescription::set_rrp(vision::RrpCoord first, vision::RrpCoord second) {
  const auto l1 = vision::to_location(object_, first);
  const auto l2 = vision::to_location(object_, second);
  return l1 && l2 && update_from_location(*l1, *l2);
}

bool GraspDescription::set_relative(const RelativeLocation& relative) {
  if (object_.contours.empty()) return false;
  const auto [p1, p2] = points_of(frame_, relative);
  if (!std::isfinite(p1.x) || !std::isfinite(p1.y) || !std::isfinite(p2.x) || !std::isfinite(p2.y)) return false;
  const auto l1 = nearest_contour_point(object_, p1);
  const auto l2 = nearest_contour_point(object_, p2);
  return l1 && l2 && update_from_location(*l1, *l2);
}

bool GraspDescription::update_from_location(vision::LocationCoord first, vision::LocationCoord second) {
  const auto p1 = vision::point_at(object_, first);
  const auto p2 = vision::point_at(object_, second);
  const auto r1 = vision::to_rrp(object_, first);
  const auto r2 = vision::to_rrp(object_, second);
  if (!p1 || !p2 || !r1 || !r2 || !(object_.moments.area_px2 > 0.0)) return false;
  const auto relative = relative_location(frame_, *p1, *p2);
  const auto type = type_at(object_, gripper_, first, second);
  if (!relative || !type) return false;
  location1_ = first;
  location2_ = second;
  rrp1_ = *r1;
  rrp2_ = *r2;
  relative_ = *relative;
  type_ = *type;
  point1_ = *p1;
  point2_ = *p2;
  return true;
}

}  // namespace agarre::grasp
