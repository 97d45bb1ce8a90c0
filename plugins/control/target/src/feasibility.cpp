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

bool corners_inside(const std::array<vision::Projection, 4>& corners, const vision::CameraIntrinsics& camera,
                    const char* name, std::vector<std::string>& reasons) {
  bool inside = true;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const vision::Projection& p = corners[i];
    if (p.ok()) continue;
    inside = false;
    std::ostringstream out;
    out << "target bounding box corner P_bb" << i + 1 << "* ";
    if (p.has_pixel()) {
      out << "projects outside the " << name << " image, at (" << p.pixel.u_px << ", " << p.pixel.v_px
          << ") px; the image is " << camera.width_px << "x" << camera.height_px;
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
                        std::vector<std::string>& reasons) {
  const bool left = corners_inside(left_corners, head.left, "left", reasons);
  const bool right = corners_inside(right_corners, head.right, "right", reasons);
  return left && right;
}

}  // namespace agarre::control
