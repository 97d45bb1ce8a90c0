#include "agarre/control/target_measurement.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "agarre/vision/reconstruction.hpp"

namespace agarre::control {

namespace {

struct Line3 {
  Eigen::Vector3d point;
  Eigen::Vector3d direction;  // unit
};

Line3 through(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return {a, (b - a).normalized()}; }

Eigen::Vector3d foot_on(const Line3& line, const Eigen::Vector3d& p) {
  return line.point + (p - line.point).dot(line.direction) * line.direction;
}

// Sizes below this (m) are no size: a grasp of coincident points, a flat box.
constexpr double kMinLength_m = 1e-6;
// The two width sides are equally near the grasp when their distances differ by less than this.
constexpr double kBaseTie_m = 0.002;
constexpr double kBaseTieFraction = 0.05;  // of the sum of the two distances

}  // namespace

TargetMeasurement measure_target_parameters(const vision::StereoHead& head, const GraspView& view,
                                            const LandmarkSegment& left_landmark, double max_turn_deg) {
  TargetMeasurement out;
  // d_g1,2 from the reconstructed grasp points (algorithm 6.3, first block).
  const vision::Reconstruction g1 = vision::reconstruct(head, view.g1.left, view.g1.right, vision::CameraSide::left);
  const vision::Reconstruction g2 = vision::reconstruct(head, view.g2.left, view.g2.right, vision::CameraSide::left);
  if (!g1.ok() || !g2.ok()) {
    out.error = g1.ok() ? "grasp point 2" : "grasp point 1";
    out.error += " cannot be reconstructed: ";
    out.error += vision::to_string(g1.ok() ? g2.status : g1.status);
    return out;
  }
  TargetParameters t;
  t.g1_m = g1.point_m;
  t.g2_m = g2.point_m;
  const double grasp_size = (t.g2_m - t.g1_m).norm();
  if (grasp_size < kMinLength_m) {
    out.error = "the grasp points coincide in 3D: the grasp has no size";
    return out;
  }

  // The grasp-aligned box (algorithm 6.3, second block).
  GraspAlignedBoxResult box = grasp_aligned_box(head, view);
  if (!box.box) {
    out.error = box.error;
    return out;
  }
  t.current_box = *box.box;
  const std::array<Eigen::Vector3d, 4>& c = t.current_box.corners_m;
  const std::array<Line3, 2> width_sides = {through(c[0], c[1]), through(c[3], c[2])};  // v'min, v'max
  const Eigen::Vector3d centre = 0.5 * (t.g1_m + t.g2_m);  // P_gc

  // The base segment is the width side closer to the grasp; d_bl,g its distance (algorithm 6.3).
  const double d0 = (foot_on(width_sides[0], centre) - centre).norm();
  const double d1 = (foot_on(width_sides[1], centre) - centre).norm();
  t.base_side = d0 <= d1 ? 0 : 1;
  // A grasp across the middle of its box (a disk, a bar held at its centre) has no nearer side.
  // Either may be the base; the one whose target needs the smaller turn of the grasp is taken,
  // not the one a pixel of noise makes nearer. So is it when the nearer side's target would turn
  // the grasp by more than max_turn_deg (departures 15 and 18: docs/control.md).
  // The side whose target keeps point 1 on the side it is now: a turn of at most 90°.
  const Eigen::Vector3d towards_side0 = 0.5 * (c[0] + c[1]) - 0.5 * (c[3] + c[2]);
  const double orientation0 = (t.g2_m - t.g1_m).cross(towards_side0).z();
  const int side0 = (orientation0 > 0.0 ? 1 : -1) * left_landmark.handedness();
  const double along_landmark = left_landmark.direction.dot(t.g1_m - t.g2_m);
  const int smaller_turn_side = side0 * along_landmark >= 0.0 ? 0 : 1;
  // The cosine of that smaller turn; the other side turns by 180° minus it.
  const double smaller_turn_cosine = std::abs(along_landmark) / grasp_size;
  const bool tie = std::abs(d0 - d1) <= kBaseTie_m + kBaseTieFraction * (d0 + d1);
  // The nearer side's turn is 180° minus the smaller one: more than max_turn_deg when the smaller
  // is less than 180° - max_turn_deg. The four-d.o.f. law cannot follow a turn of about 180° (the
  // error has no rotation in it) and a two-finger gripper never needs one.
  const bool nearer_turns_too_far =
      max_turn_deg < 180.0 && smaller_turn_cosine > std::cos((180.0 - max_turn_deg) * std::numbers::pi / 180.0);
  if (tie || nearer_turns_too_far) t.base_side = smaller_turn_side;
  const Line3& base = width_sides[static_cast<std::size_t>(t.base_side)];
  const std::array<Eigen::Vector3d, 2> base_ends =
      t.base_side == 0 ? std::array<Eigen::Vector3d, 2>{c[0], c[1]} : std::array<Eigen::Vector3d, 2>{c[3], c[2]};
  const std::array<Eigen::Vector3d, 2> far_ends =
      t.base_side == 0 ? std::array<Eigen::Vector3d, 2>{c[3], c[2]} : std::array<Eigen::Vector3d, 2>{c[0], c[1]};
  const Eigen::Vector3d far_mid = 0.5 * (far_ends[0] + far_ends[1]);
  const Eigen::Vector3d far_foot = foot_on(base, far_mid);
  const double height = (far_mid - far_foot).norm();  // h_bb: between the two width sides
  if (height < kMinLength_m) {
    out.error = "the object has no extent across the grasp line: its bounding box is flat";
    return out;
  }
  // l_gl,bl: the normal to the grasp at P_gc, towards the base (taken from the box, which is
  // defined even when the grasp lies on the base itself).
  const Eigen::Vector3d towards_base = (far_foot - far_mid) / height;

  // w_bb1, w_bb2 (algorithm 6.4): along the base from P_blt, the foot of l_gl,bl.
  const Eigen::Vector3d p_blt = foot_on(base, centre);
  auto along = [&](const Eigen::Vector3d& p) { return (p - p_blt).dot(base.direction); };
  const double g1_along = along(t.g1_m);
  const double e0 = along(base_ends[0]);
  const double e1 = along(base_ends[1]);
  if (!(e0 * e1 < 0.0) || g1_along == 0.0) {
    out.error = "the grasp centre does not lie between the ends of the base segment";
    return out;
  }
  const bool end0_on_g1_side = (e0 < 0.0) == (g1_along < 0.0);
  const double w1 = std::abs(end0_on_g1_side ? e0 : e1);
  const double w2 = std::abs(end0_on_g1_side ? e1 : e0);

  // side_g1,2: the target is a rotation of the current grasp and box in their plane, never a mirror.
  const double orientation = (t.g2_m - t.g1_m).cross(towards_base).z();
  if (std::abs(orientation) < kMinLength_m * kMinLength_m) {
    out.error = "the object plane is seen edge-on: the grasp's orientation cannot be told";
    return out;
  }
  const int side = (orientation > 0.0 ? 1 : -1) * left_landmark.handedness();

  t.grasp = {(p_blt - centre).norm(), grasp_size, side};
  t.box = {w1, w2, height, side};
  out.parameters = t;
  return out;
}

}  // namespace agarre::control
