#include "agarre/control/visual_features.hpp"

#include <cmath>
#include <sstream>

namespace agarre::control {

const char* to_string(DofMode mode) { return mode == DofMode::four ? "4" : "6"; }

ServoFeatures ServoFeatures::grasp(const StereoPixel& g1, const StereoPixel& g2) {
  ServoFeatures f;
  f.points[0] = g1;
  f.points[1] = g2;
  f.point_count = kGraspPointCount;
  return f;
}

bool ServoFeatures::add_extra(const StereoPixel& point) {
  if (point_count < kGraspPointCount || point_count >= kMaxFeaturePoints) return false;
  points[static_cast<std::size_t>(point_count++)] = point;
  return true;
}

namespace {

const char* point_name(int index) { return index == 0 ? "grasp point 1" : index == 1 ? "grasp point 2" : "extra point"; }

std::string describe_lost(int index, vision::CameraSide side, const vision::Pixel& p, const char* why) {
  std::ostringstream out;
  out << point_name(index);
  if (index >= kGraspPointCount) out << ' ' << index - kGraspPointCount + 1;
  out << " is " << why << " in the " << vision::to_string(side) << " image (" << p.u_px << ", " << p.v_px << ")";
  return out.str();
}

}  // namespace

std::string lost_feature_reason(const vision::StereoHead& head, const ServoFeatures& features) {
  if (features.point_count < kGraspPointCount || features.point_count > kMaxFeaturePoints) {
    return "the features have " + std::to_string(features.point_count) + " points, expected 2 grasp points and up to " +
           std::to_string(kMaxExtraPoints) + " extra points";
  }
  for (int i = 0; i < features.point_count; ++i) {
    const StereoPixel& p = features.points[static_cast<std::size_t>(i)];
    for (const vision::CameraSide side : {vision::CameraSide::left, vision::CameraSide::right}) {
      const vision::Pixel& px = side == vision::CameraSide::left ? p.left : p.right;
      if (!(std::isfinite(px.u_px) && std::isfinite(px.v_px))) return describe_lost(i, side, px, "not finite");
      if (!head.camera(side).contains(px)) return describe_lost(i, side, px, "off the image");
    }
  }
  return {};
}

void normalised_features(const vision::StereoHead& head, const ServoFeatures& features, FeatureVector& s) {
  const int n = features.point_count;
  s.resize(4 * n);
  for (int i = 0; i < n; ++i) {
    const StereoPixel& p = features.points[static_cast<std::size_t>(i)];
    s.segment<2>(2 * i) = head.left.normalised(p.left);             // eqs. 6.3-6.4, left block
    s.segment<2>(2 * n + 2 * i) = head.right.normalised(p.right);   // right block
  }
}

}  // namespace agarre::control
