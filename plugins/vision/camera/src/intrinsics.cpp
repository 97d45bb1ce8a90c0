#include "agarre/vision/intrinsics.hpp"

#include <cmath>

#include "number_format.hpp"

namespace agarre::vision {
namespace {

void require_positive(std::vector<std::string>& out, const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0))
    out.push_back(std::string(name) + " must be positive and finite, got " + format_number(value));
}

}  // namespace

CameraIntrinsics CameraIntrinsics::centred(double f_m, double pixel_size_m, int width_px, int height_px) {
  CameraIntrinsics c;
  c.u0_px = (width_px - 1) / 2.0;
  c.v0_px = (height_px - 1) / 2.0;
  c.f_m = f_m;
  c.du_m = pixel_size_m;
  c.dv_m = pixel_size_m;
  c.width_px = width_px;
  c.height_px = height_px;
  return c;
}

Eigen::Matrix3d CameraIntrinsics::camera_matrix() const {
  Eigen::Matrix3d k;
  k << fx_px(), 0, u0_px,  //
      0, fy_px(), v0_px,   //
      0, 0, 1;
  return k;
}

bool CameraIntrinsics::contains(const Pixel& p) const {
  return p.u_px >= -0.5 && p.u_px < width_px - 0.5 && p.v_px >= -0.5 && p.v_px < height_px - 0.5;
}

Eigen::Vector2d CameraIntrinsics::normalised(const Pixel& p) const {
  return {du_m * (p.u_px - u0_px) / F_u_m(), dv_m * (p.v_px - v0_px) / F_v_m()};
}

Pixel CameraIntrinsics::from_normalised(const Eigen::Vector2d& xy) const {
  return {u0_px + F_u_m() * xy.x() / du_m, v0_px + F_v_m() * xy.y() / dv_m};
}

std::vector<std::string> CameraIntrinsics::problems() const {
  std::vector<std::string> out;
  if (!std::isfinite(u0_px)) out.push_back("u0_px must be finite, got " + format_number(u0_px));
  if (!std::isfinite(v0_px)) out.push_back("v0_px must be finite, got " + format_number(v0_px));
  require_positive(out, "f_m", f_m);
  require_positive(out, "ku", ku);
  require_positive(out, "kv", kv);
  require_positive(out, "du_m", du_m);
  require_positive(out, "dv_m", dv_m);
  if (width_px <= 0) out.push_back("width_px must be positive, got " + std::to_string(width_px));
  if (height_px <= 0) out.push_back("height_px must be positive, got " + std::to_string(height_px));
  return out;
}

IntrinsicsFromMatrix from_camera_matrix(const Eigen::Matrix3d& k, int width_px, int height_px, const PixelPitch& pitch,
                                        const std::string& matrix_name) {
  IntrinsicsFromMatrix r;
  if (!k.allFinite()) {
    r.errors.push_back(matrix_name + " has non-finite entries");
    return r;
  }
  if (k(2, 0) != 0.0 || k(2, 1) != 0.0 || k(2, 2) != 1.0) {
    r.errors.push_back(matrix_name + " last row is (" + format_number(k(2, 0)) + " " + format_number(k(2, 1)) + " " +
                       format_number(k(2, 2)) + "), expected (0 0 1)");
  }
  if (k(1, 0) != 0.0) {
    r.errors.push_back(matrix_name + " K[1][0] is " + format_number(k(1, 0)) + ", expected 0");
  }
  const double fx = k(0, 0), fy = k(1, 1);
  if (!(fx > 0.0)) r.errors.push_back(matrix_name + " fx (K[0][0]) must be positive, got " + format_number(fx));
  if (!(fy > 0.0)) r.errors.push_back(matrix_name + " fy (K[1][1]) must be positive, got " + format_number(fy));
  if (!(std::isfinite(pitch.du_m) && pitch.du_m > 0.0 && std::isfinite(pitch.dv_m) && pitch.dv_m > 0.0)) {
    r.errors.push_back("pixel pitch must be positive, got " + format_number(pitch.du_m) + " x " +
                       format_number(pitch.dv_m) + " m");
  }
  if (width_px <= 0 || height_px <= 0) {
    r.errors.push_back("image size must be positive, got " + std::to_string(width_px) + "x" +
                       std::to_string(height_px));
  }
  if (!r.errors.empty()) return r;
  if (k(0, 1) != 0.0) {
    r.warnings.push_back(matrix_name + " skew K[0][1] = " + format_number(k(0, 1)) +
                         " is ignored: the model has rectangular pixels");
  }
  CameraIntrinsics c;
  c.u0_px = k(0, 2);
  c.v0_px = k(1, 2);
  c.du_m = pitch.du_m;
  c.dv_m = pitch.dv_m;
  c.kv = 1.0;  // Tsai's convention: the vertical scale factor is 1
  c.f_m = fy * pitch.dv_m;
  c.ku = fx * pitch.du_m / c.f_m;
  c.width_px = width_px;
  c.height_px = height_px;
  r.intrinsics = c;
  return r;
}

}  // namespace agarre::vision
