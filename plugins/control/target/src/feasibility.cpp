#include "agarre/control/feasibility.hpp"

#include <sstream>

namespace agarre::control {

bool grasp_size_test(double grasp_size_m, double landmark_length_m, std::vector<std::string>& reasons) {
  if (grasp_size_m <= landmark_length_m) return true;
  std::ostringstream out;
  out << "the grasp is " << grasp_size_m * 1000.0 << " mm wide, wider than the landmark segment ("
      << landmark_length_m * 1000.0 << " mm, the gripper's largest opening)";
  reasons.push_back(out.str());
  return false;
}

namespace {

// Within `margin_px` of the image: -0.5 - margin <= u < width - 0.5 + margin, the same for v.
bool near_image(const vision::Projection& p, const vision::CameraIntrinsics& camera, double margin_px) {
  return p.has_pixel() && p.pixel.u_px >= -0.5 - margin_px && p.pixel.u_px < camera.width_px - 0.5 + margin_px &&
         p.pixel.v_px >= -0.5 - margin_px && p.pixel.v_px < camera.height_px - 0.5 + margin_px;
}

bool corners_inside(const std::array<vision::Projection, 4>& corners, const vision::CameraIntrinsics& camera,
                    const char* name, double margin_px, std::vector<std::string>& reasons) {
  bool inside = true;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const vision::Projection& p = corners[i];
    if (p.ok() || (margin_px > 0.0 && p.status == vision::ProjectionStatus::outside_image &&
                   near_image(p, camera, margin_px)))
      continue;
    inside = false;
    std::ostringstream out;
    out << "target bounding box corner P_bb" << i + 1 << "* ";
    if (p.has_pixel()) {
      out << "projects outside the " << name << " image, at (" << p.pixel.u_px << ", " << p.pixel.v_px
          << ") px; the image is " << camera.width_px << "x" << camera.height_px;
      if (margin_px > 0.0) out << " (observability_margin_px " << margin_px << ")";
    } else {
      out << "has no image in the " << name << " camera: " << vision::to_string(p.status);
    }
    reasons.push_back(out.str());
  }
  return inside;
}

}  // namespace

bool observability_test(const std::array<vision::Projection, 4>& left_corners,
                        const std::array<vision::Projection, 4>& right_corners, const vision::StereoHead& head,
                        std::vector<std::string>& reasons, double margin_px) {
  const bool left = corners_inside(left_corners, head.left, "left", margin_px, reasons);
  const bool right = corners_inside(right_corners, head.right, "right", margin_px, reasons);
  return left && right;
}

}  // namespace agarre::control
