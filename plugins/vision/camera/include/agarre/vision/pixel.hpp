// A point in image space (u, v) in pixels, and which camera of the stereo head it belongs to.
#pragma once

namespace agarre::vision {

// Image coordinates as OpenCV uses them: u to the right (columns), v down (rows), the centre of
// the top-left pixel at (0, 0). A pixel (i, j) covers [i - 0.5, i + 0.5) x [j - 0.5, j + 0.5).
struct Pixel {
  double u_px = 0.0;
  double v_px = 0.0;
  friend bool operator==(const Pixel&, const Pixel&) = default;
};

// c ∈ {l, r} in the thesis.
enum class CameraSide { left, right };

inline const char* to_string(CameraSide side) { return side == CameraSide::left ? "left" : "right"; }

}  // namespace agarre::vision
