#include "agarre/vision/stereo_head.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "agarre/text/fixed.hpp"
#include "number_format.hpp"

namespace agarre::vision {
namespace {

using text::fixed;

std::string size_text(const CameraIntrinsics& c) {
  return std::to_string(c.width_px) + "x" + std::to_string(c.height_px);
}

double relative_difference(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), std::abs(b)); }

}  // namespace

RigidTransform StereoHead::right_from_left_or_ideal() const {
  if (right_from_left) return *right_from_left;
  return RigidTransform::translation({-baseline_m, 0.0, 0.0});
}

RigidTransform StereoHead::camera_from_camera(CameraSide to, CameraSide from) const {
  if (to == from) return RigidTransform();
  const RigidTransform r_from_l = right_from_left_or_ideal();
  return to == CameraSide::right ? r_from_l : r_from_l.inverse();
}

Eigen::Vector3d StereoHead::transfer(const Eigen::Vector3d& point_m, CameraSide from, CameraSide to) const {
  return camera_from_camera(to, from).apply(point_m);
}

std::vector<std::string> StereoHead::problems() const {
  std::vector<std::string> out;
  for (const auto& p : left.problems()) out.push_back("left camera: " + p);
  for (const auto& p : right.problems()) out.push_back("right camera: " + p);
  if (!(std::isfinite(baseline_m) && baseline_m > 0.0))
    out.push_back("baseline_m must be positive and finite, got " + format_number(baseline_m));
  if (left.width_px != right.width_px || left.height_px != right.height_px)
    out.push_back("left and right image sizes differ (" + size_text(left) + " vs " + size_text(right) + ")");
  if (right_from_left) {
    // The right camera's origin in the left frame: P^r = 0  <=>  P^l = -R^t t.
    const Eigen::Vector3d origin = right_from_left->inverse().translation_m();
    if (!(origin.x() > 0.0)) {
      out.push_back("right_from_left puts the right camera at x = " + format_number(origin.x()) +
                    " m in the left camera's frame; it must be on the +X side (eq. 4.5: ^rt_l = (-b, 0, 0)): "
                    "are left and right swapped?");
    }
  }
  return out;
}

std::vector<std::string> StereoHead::warnings() const {
  std::vector<std::string> out;
  const double fx_diff = relative_difference(left.fx_px(), right.fx_px());
  const double fy_diff = relative_difference(left.fy_px(), right.fy_px());
  if (fx_diff > kFocalLengthMismatchWarning || fy_diff > kFocalLengthMismatchWarning) {
    out.push_back("left and right focal lengths differ by " + fixed(100.0 * std::max(fx_diff, fy_diff), 1) + "% (fx " +
                  fixed(left.fx_px(), 1) + " vs " + fixed(right.fx_px(), 1) + " px, fy " + fixed(left.fy_px(), 1) +
                  " vs " + fixed(right.fy_px(), 1) + " px): reconstruction (eq. 4.6) assumes identical cameras");
  }
  if (right_from_left) {
    const Eigen::Vector3d origin = right_from_left->inverse().translation_m();
    const double length = origin.norm();
    if (baseline_m > 0.0 && relative_difference(length, baseline_m) > kBaselineMismatchWarning) {
      out.push_back("right_from_left places the cameras " + format_number(length) + " m apart but baseline_m is " +
                    format_number(baseline_m));
    }
    const double rotation = right_from_left->rotation_angle_rad();
    if (rotation > kAxisMisalignmentWarningRad) {
      out.push_back("right_from_left rotates the right camera by " + fixed(rotation * 180.0 / std::numbers::pi, 2) +
                    " deg: the model assumes parallel optical axes (eq. 4.3); reconstruction ignores the rotation");
    }
    if (length > 0.0) {
      const double off_axis = std::acos(std::clamp(origin.x() / length, -1.0, 1.0));
      if (origin.x() > 0.0 && off_axis > kAxisMisalignmentWarningRad) {
        out.push_back("right_from_left offsets the right camera " + fixed(off_axis * 180.0 / std::numbers::pi, 2) +
                      " deg off the X axis: the model assumes a horizontal baseline (eq. 4.4)");
      }
    }
  }
  return out;
}

}  // namespace agarre::vision
