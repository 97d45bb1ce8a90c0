#include "agarre/grasp/gripper.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace agarre::grasp {

namespace {

void require_positive(double value, const char* name) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(std::string(name) + " must be positive and finite (got " + std::to_string(value) + ")");
}

}  // namespace

double projected_width_px(double width_m, double depth_m, double focal_length_px) {
  require_positive(width_m, "finger width (m)");
  require_positive(depth_m, "depth (m)");
  require_positive(focal_length_px, "focal length (px)");
  return width_m * focal_length_px / depth_m;
}

int k_from_finger_width(double finger_width_px) {
  if (!std::isfinite(finger_width_px) || finger_width_px <= 0.0) return 1;
  return std::max(1, static_cast<int>(std::lround(finger_width_px / 2.0)));
}

void validate(const GripperModel& gripper) {
  require_positive(gripper.finger_width_px, "gripper.finger_width_px");
  if (!std::isfinite(gripper.min_opening_px) || gripper.min_opening_px < 0.0)
    throw std::invalid_argument("gripper.min_opening_px must be >= 0 and finite");
  if (!std::isfinite(gripper.max_opening_px) || gripper.max_opening_px <= gripper.min_opening_px)
    throw std::invalid_argument("gripper.max_opening_px must be finite and greater than gripper.min_opening_px");
  if (!std::isfinite(gripper.pad_width_px) || gripper.pad_width_px < 0.0)
    throw std::invalid_argument("gripper.pad_width_px must be >= 0 and finite");
  if (!std::isfinite(gripper.pad_reach_px) || gripper.pad_reach_px < 0.0)
    throw std::invalid_argument("gripper.pad_reach_px must be >= 0 and finite");
}

}  // namespace agarre::grasp
