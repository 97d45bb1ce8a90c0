#include "agarre/control/servo_target.hpp"

#include <cmath>
#include <sstream>

#include "agarre/vision/reconstruction.hpp"

namespace agarre::control {

ServoTargetResult make_servo_target(const vision::StereoHead& head, const StereoPixel* pixels, int point_count) {
  ServoTargetResult out;
  if (point_count < kGraspPointCount || point_count > kMaxFeaturePoints) {
    out.error = "a target has 2 to " + std::to_string(kMaxFeaturePoints) + " points, got " + std::to_string(point_count);
    return out;
  }
  ServoTarget target;
  target.point_count = point_count;
  for (int i = 0; i < point_count; ++i) {
    const StereoPixel& p = pixels[i];
    const vision::Reconstruction left = vision::reconstruct(head, p.left, p.right, vision::CameraSide::left);
    const vision::Reconstruction right = vision::reconstruct(head, p.left, p.right, vision::CameraSide::right);
    if (!left.ok() || !right.ok()) {
      out.error = "target point " + std::to_string(i + 1) + " cannot be reconstructed: " +
                  vision::to_string(left.ok() ? right.status : left.status);
      return out;
    }
    target.points[static_cast<std::size_t>(i)] = {p, left.point_m.z(), right.point_m.z()};
  }
  out.target = target;
  return out;
}

std::string invalid_target_reason(const ServoTarget& target, int point_count) {
  std::ostringstream out;
  if (target.point_count != point_count) {
    out << "the target has " << target.point_count << " points and the features " << point_count;
    return out.str();
  }
  for (int i = 0; i < target.point_count; ++i) {
    const ServoTargetPoint& p = target.points[static_cast<std::size_t>(i)];
    const bool pixels_finite = std::isfinite(p.pixels.left.u_px) && std::isfinite(p.pixels.left.v_px) &&
                               std::isfinite(p.pixels.right.u_px) && std::isfinite(p.pixels.right.v_px);
    if (!pixels_finite) {
      out << "target point " << i + 1 << " has non-finite pixel coordinates";
      return out.str();
    }
    if (!(std::isfinite(p.left_depth_m) && p.left_depth_m > 0.0 && std::isfinite(p.right_depth_m) &&
          p.right_depth_m > 0.0)) {
      out << "target point " << i + 1 << " has depths " << p.left_depth_m << " m (left) and " << p.right_depth_m
          << " m (right); both must be positive (in front of the cameras)";
      return out.str();
    }
  }
  return {};
}

}  // namespace agarre::control
