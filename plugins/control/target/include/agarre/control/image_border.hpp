// The border of the image closest to where the gripper's fingers appear (or would appear),
// which the landmark procedure takes as its reference side (thesis §6.4.5, figure 6.2).
#pragma once

#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "agarre/vision/intrinsics.hpp"
#include "agarre/vision/pixel.hpp"

namespace agarre::control {

enum class ImageBorder { top, bottom, left, right };

const char* to_string(ImageBorder border);
// "top", "bottom", "left", "right"; nullopt for anything else.
std::optional<ImageBorder> parse_image_border(std::string_view text);

// Unit vector (u, v) pointing out of the image through `border` (bottom: (0, 1), v is down).
Eigen::Vector2d outward_direction(ImageBorder border);
// Distance in pixels from `p` to the line of the border (the outer edge of the last pixels).
double distance_to_border(const vision::CameraIntrinsics& camera, const vision::Pixel& p, ImageBorder border);

}  // namespace agarre::control
