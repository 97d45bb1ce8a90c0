#include "agarre/control/image_border.hpp"

namespace agarre::control {

const char* to_string(ImageBorder border) {
  switch (border) {
    case ImageBorder::top:
      return "top";
    case ImageBorder::bottom:
      return "bottom";
    case ImageBorder::left:
      return "left";
    case ImageBorder::right:
      return "right";
  }
  return "unknown";
}

std::optional<ImageBorder> parse_image_border(std::string_view text) {
  for (const ImageBorder b : {ImageBorder::top, ImageBorder::bottom, ImageBorder::left, ImageBorder::right}) {
    if (text == to_string(b)) return b;
  }
  return std::nullopt;
}

Eigen::Vector2d outward_direction(ImageBorder border) {
  switch (border) {
    case ImageBorder::top:
      return {0.0, -1.0};
    case ImageBorder::bottom:
      return {0.0, 1.0};
    case ImageBorder::left:
      return {-1.0, 0.0};
    case ImageBorder::right:
      return {1.0, 0.0};
  }
  return {0.0, 1.0};
}

double distance_to_border(const vision::CameraIntrinsics& camera, const vision::Pixel& p, ImageBorder border) {
  // Pixel centres are integers (pixel.hpp): the image spans [-0.5, dim - 0.5).
  switch (border) {
    case ImageBorder::top:
      return p.v_px + 0.5;
    case ImageBorder::bottom:
      return camera.height_px - 0.5 - p.v_px;
    case ImageBorder::left:
      return p.u_px + 0.5;
    case ImageBorder::right:
      return camera.width_px - 0.5 - p.u_px;
  }
  return 0.0;
}

}  // namespace agarre::control
