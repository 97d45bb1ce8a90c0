// The visual features of the control law (thesis §6.3.2, eqs. 6.1-6.4): the grasp points (and
// any extra object points) in both images, in pixels, and the vector s of their normalised
// image coordinates.
#pragma once

#include <array>
#include <string>

#include "agarre/control/servo_dimensions.hpp"
#include "agarre/vision/pixel.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::control {

// One point of the object seen by both cameras: a stereo correspondence.
struct StereoPixel {
  vision::Pixel left;
  vision::Pixel right;
  friend bool operator==(const StereoPixel&, const StereoPixel&) = default;
};

// s_m of eq. 6.1 as points: [0] and [1] are the grasp points p_g1 and p_g2, the others extra
// object points. A plain value with fixed capacity (no allocation when copied).
struct ServoFeatures {
  std::array<StereoPixel, kMaxFeaturePoints> points{};
  int point_count = kGraspPointCount;

  static ServoFeatures grasp(const StereoPixel& g1, const StereoPixel& g2);
  // Appends an extra point; false (and nothing changed) when the capacity is full.
  bool add_extra(const StereoPixel& point);
};

// Why a set of feature points cannot be used; empty when it can. A point is lost when a
// coordinate is not finite or it is not on its image (the tracker cannot follow it there).
std::string lost_feature_reason(const vision::StereoHead& head, const ServoFeatures& features);

// s of eq. 6.2: x = d_u (u - u0) / F_u, y = d_v (v - v0) / F_v (eqs. 6.3-6.4) of every point,
// left image first (all points), then right. `s` is resized to 4 * point_count rows.
void normalised_features(const vision::StereoHead& head, const ServoFeatures& features, FeatureVector& s);

}  // namespace agarre::control
