#include "agarre/control/grasp_aligned_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "unbounded_reconstruction.hpp"

namespace agarre::control {

namespace {

bool finite(const vision::Pixel& p) { return std::isfinite(p.u_px) && std::isfinite(p.v_px); }

double wrap_angle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// The box of the object (contour and grasp points) in the frame turned by α, back in the image.
std::optional<std::array<vision::Pixel, 4>> aligned_corners(std::span<const cv::Point2d> contour, const StereoPixel& g1,
                                                            const StereoPixel& g2, bool left, double alpha) {
  const double c = std::cos(alpha);
  const double s = std::sin(alpha);
  double u_min = std::numeric_limits<double>::infinity();
  double v_min = u_min;
  double u_max = -u_min;
  double v_max = -u_min;
  auto include = [&](double u, double v) {
    const double ur = c * u + s * v;   // rotated by -α
    const double vr = -s * u + c * v;
    u_min = std::min(u_min, ur);
    u_max = std::max(u_max, ur);
    v_min = std::min(v_min, vr);
    v_max = std::max(v_max, vr);
  };
  for (const cv::Point2d& p : contour) {
    if (!(std::isfinite(p.x) && std::isfinite(p.y))) return std::nullopt;
    include(p.x, p.y);
  }
  for (const StereoPixel* g : {&g1, &g2}) {
    const vision::Pixel& p = left ? g->left : g->right;
    include(p.u_px, p.v_px);
  }
  auto back = [&](double ur, double vr) { return vision::Pixel{c * ur - s * vr, s * ur + c * vr}; };  // by +α
  return std::array<vision::Pixel, 4>{back(u_min, v_min), back(u_max, v_min), back(u_max, v_max), back(u_min, v_max)};
}

}  // namespace

GraspAlignedBoxResult grasp_aligned_box(const vision::StereoHead& head, const GraspView& view) {
  GraspAlignedBoxResult out;
  if (!(finite(view.g1.left) && finite(view.g1.right) && finite(view.g2.left) && finite(view.g2.right))) {
    out.error = "the grasp points have non-finite coordinates";
    return out;
  }
  if (view.left_contour.empty() || view.right_contour.empty()) {
    out.error = std::string("no object contour in the ") + (view.left_contour.empty() ? "left" : "right") + " image";
    return out;
  }
  const double du_l = view.g2.left.u_px - view.g1.left.u_px;
  const double dv_l = view.g2.left.v_px - view.g1.left.v_px;
  const double du_r = view.g2.right.u_px - view.g1.right.u_px;
  const double dv_r = view.g2.right.v_px - view.g1.right.v_px;
  if (std::hypot(du_l, dv_l) < 1e-9 || std::hypot(du_r, dv_r) < 1e-9) {
    out.error = std::string("the grasp points coincide in the ") + (std::hypot(du_l, dv_l) < 1e-9 ? "left" : "right") +
                " image: the grasp has no direction";
    return out;
  }
  GraspAlignedBox box;
  const double alpha_l = std::atan2(dv_l, du_l);  // α_l
  const double alpha_r = std::atan2(dv_r, du_r);  // α_r
  box.inclination_rad = wrap_angle(alpha_l + 0.5 * wrap_angle(alpha_r - alpha_l));  // the mean, across ±π too
  const auto left = aligned_corners(view.left_contour, view.g1, view.g2, true, box.inclination_rad);
  const auto right = aligned_corners(view.right_contour, view.g1, view.g2, false, box.inclination_rad);
  if (!left || !right) {
    out.error = std::string("the ") + (left ? "right" : "left") + " contour has non-finite points";
    return out;
  }
  box.left = *left;
  box.right = *right;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto p = reconstruct_unbounded(head, box.left[i], box.right[i], vision::CameraSide::left);
    if (!p) {
      out.error = "corner " + std::to_string(i + 1) +
                  " of the grasp-aligned box has no positive disparity between the images: are the contours of the "
                  "same object?";
      return out;
    }
    box.corners_m[i] = *p;
  }
  out.box = box;
  return out;
}

}  // namespace agarre::control
