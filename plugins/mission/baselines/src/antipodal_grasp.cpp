// The antipodal baseline grasp: a sampler of contact pairs on the external contour, kept by
// force closure and scored. Two contacts with Coulomb friction mu grasp a planar object in force
// closure when the line joining them lies inside both friction cones (half-angle atan(mu)); the
// finger at point 1 pushes along p1 -> p2, the other along p2 -> p1. Beyond force closure a pair
// must fit the gripper (opening range), squeeze material (the middle of the line inside the
// silhouette) and leave room for the fingers just outside the contacts.
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>

#include "agarre/baselines/baseline_grasps.hpp"

namespace agarre::baselines {
namespace {

double angle_between(cv::Point2d a, cv::Point2d b) { return std::acos(std::clamp(a.dot(b), -1.0, 1.0)); }

bool outside_material(const vision::ObjectDescription& object, cv::Point2d p) {
  if (!inside(object.external().points, p)) return true;
  for (const vision::Contour& hole : object.holes())
    if (inside(hole.points, p)) return true;
  return false;
}

}  // namespace

BaselineResult antipodal_grasp(const vision::ObjectDescription& object, const AntipodalParams& params,
                               const std::pair<cv::Point2d, cv::Point2d>* previous) {
  BaselineResult result;
  if (object.contours.empty() || object.external().points.size() < 8) {
    result.reason = "the object has no usable external contour";
    return result;
  }
  const std::vector<cv::Point2d>& ring = object.external().points;
  const int n = static_cast<int>(ring.size());
  const int samples = std::max(4, std::min(params.samples, n));
  const int k = params.normal_k > 0 ? params.normal_k : std::max(2, static_cast<int>(params.gripper.finger_width_px / 2.0));
  const double cone = std::atan(params.friction);
  const double scale = std::sqrt(std::max(object.moments.area_px2, 1.0));
  const cv::Point2d c = object.moments.centroid;
  const double clearance = std::max(2.0, params.gripper.finger_width_px / 2.0);

  std::vector<int> index(static_cast<std::size_t>(samples));
  std::vector<cv::Point2d> normal(static_cast<std::size_t>(samples));
  const double max_turn = params.max_turn_deg * 3.14159265358979 / 180.0;
  for (int s = 0; s < samples; ++s) {
    const int i = static_cast<int>(static_cast<long long>(s) * n / samples);
    index[static_cast<std::size_t>(s)] = i;
    // A fingertip on a corner has no normal to push along: the chord from the points k before
    // to the points k after averages the two sides into a diagonal that passes the cone test.
    // Such points are left out (a zero normal).
    const cv::Point2d before = ring[static_cast<std::size_t>(i)] - ring[static_cast<std::size_t>(((i - k) % n + n) % n)];
    const cv::Point2d after = ring[static_cast<std::size_t>((i + k) % n)] - ring[static_cast<std::size_t>(i)];
    const double nb = std::hypot(before.x, before.y);
    const double na = std::hypot(after.x, after.y);
    const bool flat = nb > 1e-9 && na > 1e-9 && angle_between(before / nb, after / na) <= max_turn;
    normal[static_cast<std::size_t>(s)] = flat ? inward_normal(ring, i, k) : cv::Point2d(0.0, 0.0);
  }

  double best_score = -std::numeric_limits<double>::infinity();
  ContactPair best;
  int tried = 0;
  for (int a = 0; a < samples; ++a) {
    for (int b = a + 1; b < samples; ++b) {
      const cv::Point2d p1 = ring[static_cast<std::size_t>(index[static_cast<std::size_t>(a)])];
      const cv::Point2d p2 = ring[static_cast<std::size_t>(index[static_cast<std::size_t>(b)])];
      const cv::Point2d d = p2 - p1;
      const double opening = std::hypot(d.x, d.y);
      if (opening < 1e-9 || opening < params.gripper.min_opening_px || opening > params.gripper.max_opening_px) continue;
      const cv::Point2d u = d / opening;
      const cv::Point2d n1 = normal[static_cast<std::size_t>(a)];
      const cv::Point2d n2 = normal[static_cast<std::size_t>(b)];
      if (n1.dot(n1) < 0.5 || n2.dot(n2) < 0.5) continue;
      const double worst = std::max(angle_between(n1, u), angle_between(n2, -u));
      if (worst > cone) continue;  // not in force closure
      ++tried;
      // Distance from the centroid to the grasp line: torques from gravity and inertia.
      const cv::Point2d w = c - p1;
      const double off_centre = std::abs(w.x * u.y - w.y * u.x) / scale;
      double score = 1.0 - worst / cone - params.centroid_weight * off_centre - params.opening_weight * opening / scale;
      if (previous != nullptr) {
        const double same = std::hypot(p1.x - previous->first.x, p1.y - previous->first.y) +
                            std::hypot(p2.x - previous->second.x, p2.y - previous->second.y);
        const double swapped = std::hypot(p1.x - previous->second.x, p1.y - previous->second.y) +
                               std::hypot(p2.x - previous->first.x, p2.y - previous->first.y);
        score -= params.stickiness * std::min(same, swapped) / scale;
      }
      if (score <= best_score) continue;
      // The costlier tests only for a pair that would win.
      if (outside_material(object, 0.5 * (p1 + p2))) continue;  // squeezes a gap
      if (!outside_material(object, p1 - clearance * u) || !outside_material(object, p2 + clearance * u)) continue;  // no room for a finger
      ++result.candidates;
      if (score > best_score) {
        best_score = score;
        best.first = {0, index[static_cast<std::size_t>(a)]};
        best.second = {0, index[static_cast<std::size_t>(b)]};
        best.point1 = p1;
        best.point2 = p2;
        best.score = score;
      }
    }
  }
  if (!result.pair && result.candidates == 0) {
    result.reason = tried == 0 ? "no pair of the " + std::to_string(samples) + " sampled contour points is in force closure with mu " +
                                     std::to_string(params.friction).substr(0, 4)
                               : std::to_string(tried) + " pairs in force closure, none with room for the fingers";
    return result;
  }
  result.pair = best;
  char text[120];
  std::snprintf(text, sizeof text, "best of %d force-closure pairs, score %.3f", tried, best.score);
  result.reason = text;
  return result;
}

}  // namespace agarre::baselines
