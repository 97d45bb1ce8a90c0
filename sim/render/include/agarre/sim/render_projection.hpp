// The OpenGL projection of a simulated camera (thesis §4.1.1, eqs. 4.14-4.15): a point of the
// camera frame (X right, Y down, Z forward) lands on exactly the pixel vision::project() gives,
// u = u0 + fx X / Z, v = v0 + fy Y / Z, with pixel centres at integer coordinates (pixel.hpp).
//
// OpenGL puts the centre of window pixel (i, j) at (i + 0.5, j + 0.5). The matrix maps a point to
// window coordinates x_w = u + 0.5 and y_w = v + 0.5: GL's row j is the image's row v = j, so the
// rows glReadPixels returns (bottom row of the window first) are already in image order and need
// no flip. This mirrors the image vertically with respect to GL's usual y-up window, so
// triangles that are counter-clockwise seen from outside are clockwise in the window: the
// renderer sets glFrontFace(GL_CW).
// Depth: Z = near_m maps to NDC -1 and Z = far_m to +1 (GL's default depth range); w_clip = Z.
#pragma once

#include <Eigen/Core>

#include "agarre/vision/intrinsics.hpp"
#include "agarre/vision/pixel.hpp"

namespace agarre::sim {

// clip = M (X, Y, Z, 1):
//   [2 fx / W   0          (2 u0 + 1) / W - 1            0                 ]
//   [0          2 fy / H   (2 v0 + 1) / H - 1            0                 ]
//   [0          0          (far + near) / (far - near)   -2 far near / (far - near)]
//   [0          0          1                             0                 ]
Eigen::Matrix4d clip_from_camera(const vision::CameraIntrinsics& camera, double near_m, double far_m);

// The image pixel of a clip-space point (w > 0) for an image of width x height pixels: the
// inverse of the convention above, for tests and for checking the matrix.
vision::Pixel pixel_from_clip(const Eigen::Vector4d& clip, int width_px, int height_px);

}  // namespace agarre::sim
