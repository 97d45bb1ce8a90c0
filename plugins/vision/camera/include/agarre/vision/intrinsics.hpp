// Intrinsic and image parameters of one camera: Tsai's model without lens distortion
// (thesis §4.1.1, tables 4.1 and 4.3), and its relation to an OpenCV camera matrix K.
//
// Projection of a point (X, Y, Z) of the camera frame (eqs. 4.14-4.15):
//   u = u0 + F_u X / (d_u Z),   v = v0 + F_v Y / (d_v Z)
// Every equation of the thesis that uses the intrinsics (4.6-4.8, 4.14-4.17, 6.3-6.4, 6.10-6.11,
// 6.16-6.17) uses them only through F_u / d_u and F_v / d_v: the focal lengths in pixels, which are
// OpenCV's fx and fy. The principal point (u0, v0) is OpenCV's (cx, cy).
//
// F_u and F_v. The thesis prints F_u = f d_u, F_v = f d_v (eqs. 4.9-4.10). With d_u a pixel length
// in metres (table 4.1) that makes F_u / d_u = f, a length, and eq. 4.14 would add metres to
// pixels. Tsai's model, which the thesis cites, is u = u0 + k_u f X / (d_u Z), where k_u is the
// horizontal scale factor of table 4.1 (Tsai's s_x), which eqs. 4.9-4.10 otherwise never use. We
// therefore take
//   F_u = f k_u,  F_v = f k_v          (metres)
//   fx = F_u / d_u = f k_u / d_u,  fy = F_v / d_v = f k_v / d_v   (pixels)
// which keeps every other equation of the thesis exactly as printed (docs/calibration.md).
//
// From K to Tsai's parameters. K = [fx 0 cx; 0 fy cy; 0 0 1] fixes only u0, v0, fx and fy, so
// the split of fx and fy into f, k_u, k_v, d_u, d_v is a choice: (f, d_u, d_v) -> (s f, s d_u,
// s d_v) and (k_u, d_u) -> (s k_u, s d_u) give the same K. from_camera_matrix() takes the pixel
// pitch (d_u, d_v) from the sensor's data sheet (or a nominal value) and Tsai's convention k_v = 1:
//   d_u, d_v given;  f = fy d_v;  k_v = 1;  k_u = fx d_u / f = (fx d_u) / (fy d_v).
// A wrong pixel pitch changes f and k_u, never a projection or a reconstruction.
//
// Degenerate values, refused by problems() and from_camera_matrix():
//  - f, k_u, k_v, d_u, d_v <= 0 or not finite (fx or fy <= 0: a point at infinity, or a mirrored
//    image whose u or v axis does not follow X or Y as §4.1.1 assumes);
//  - image dimensions <= 0;
//  - in K: a last row other than (0 0 1), K(1,0) != 0, or non-finite entries.
// K's skew K(0,1) has no counterpart in Tsai's model (rectangular pixels): from_camera_matrix()
// drops it and says so.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "agarre/vision/pixel.hpp"

namespace agarre::vision {

// Size of one pixel of the sensor, d_u x d_v (table 4.1).
struct PixelPitch {
  double du_m = 6e-6;
  double dv_m = 6e-6;
  // What from_camera_matrix() assumes when a calibration file gives only K: 6 µm square pixels,
  // a common pitch for 1/3" sensors. It changes f and k_u, never a projection.
  static PixelPitch nominal() { return {}; }
};

struct CameraIntrinsics {
  double u0_px = 0.0;  // u0: principal point, where the optical axis meets the image plane
  double v0_px = 0.0;  // v0
  double f_m = 0.0;    // f: focal length
  double ku = 1.0;     // k_u: scale factor of the pixels along u (Tsai's s_x), dimensionless
  double kv = 1.0;     // k_v: scale factor along v, dimensionless
  double du_m = 0.0;   // d_u: length of a pixel along u
  double dv_m = 0.0;   // d_v: length of a pixel along v
  int width_px = 0;    // dim_u (table 4.3)
  int height_px = 0;   // dim_v

  // Builds intrinsics from a focal length, a square pixel size and an image size, with the
  // principal point at the centre of the image ((width - 1) / 2, (height - 1) / 2: pixel centres
  // are integers, see pixel.hpp) and k_u = k_v = 1.
  static CameraIntrinsics centred(double f_m, double pixel_size_m, int width_px, int height_px);

  double F_u_m() const { return f_m * ku; }        // F_u (eq. 4.9, read as f k_u: see above)
  double F_v_m() const { return f_m * kv; }        // F_v (eq. 4.10)
  double fx_px() const { return F_u_m() / du_m; }  // F_u / d_u, OpenCV's fx
  double fy_px() const { return F_v_m() / dv_m; }  // F_v / d_v, OpenCV's fy

  // K = [fx 0 u0; 0 fy v0; 0 0 1]
  Eigen::Matrix3d camera_matrix() const;

  // Whether (u, v) lies on the image: -0.5 <= u < width - 0.5 and -0.5 <= v < height - 0.5.
  bool contains(const Pixel& p) const;

  // Normalised image coordinates (x, y) = (d_u (u - u0) / F_u, d_v (v - v0) / F_v) (eqs. 6.3-6.4),
  // i.e. (X / Z, Y / Z) of the points that project onto p.
  Eigen::Vector2d normalised(const Pixel& p) const;
  Pixel from_normalised(const Eigen::Vector2d& xy) const;

  // Sentences naming each degenerate field ("f_m must be positive and finite, got 0");
  // empty when the model is usable.
  std::vector<std::string> problems() const;

  friend bool operator==(const CameraIntrinsics&, const CameraIntrinsics&) = default;
};

// Result of converting an OpenCV-style camera matrix: the intrinsics, or the reasons why not;
// notes on what the conversion dropped (skew) in either case.
struct IntrinsicsFromMatrix {
  std::optional<CameraIntrinsics> intrinsics;
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
};

// K -> Tsai (see the header comment for the convention). `matrix_name` names K in messages
// ("camera_matrix", "M1", ...).
IntrinsicsFromMatrix from_camera_matrix(const Eigen::Matrix3d& k, int width_px, int height_px,
                                        const PixelPitch& pitch = PixelPitch::nominal(),
                                        const std::string& matrix_name = "camera matrix");

}  // namespace agarre::vision
