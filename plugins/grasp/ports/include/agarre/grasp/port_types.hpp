// Port types of the grasp package: the selected grasp (thesis §5.2.5, tables 5.1 and 5.2) and
// every candidate of a search with its grasp regions (§5.2.7), with their encodings for
// recordings.
//
//   grasp.Grasp v1        the selected grasp (agarre::grasp::SelectedGrasp)
//   grasp.Candidates v1   all candidates and regions (agarre::grasp::GraspCandidates)
//
// Encoding (little-endian, ByteWriter). Location = i32 C, i32 P; RRP = i32 C, Ref, Interp;
// point = f64 u, v; evaluation = u8 type, f64 alpha1, alpha2, beta1, beta2, gamma, opening,
// q_alpha, q_beta, q_gamma, quality, i32 failing, u8 feasible.
//   Grasp: location1, location2, rrp1, rrp2, f64 distC, angleWImin, distGP1, distGP2,
//     u8 crosses_max_axis, u8 type, point1, point2, evaluation, f64 finger width, min and max
//     opening.
//   Candidates: u8 status, u32 region count, per region  i32 contour, first, count, centre,
//     f64 normal u, v, f64 turn, u32 n, n points; u32 candidate count, per candidate
//     location1, location2, point1, point2, evaluation, i32 region1, region2.
// Counts are checked against the bytes left before anything is allocated for them.
#pragma once

#include <cstdint>
#include <string>

#include "agarre/grasp/search_summary.hpp"
#include "agarre/port_type.hpp"

namespace agarre::grasp::detail {

inline constexpr std::size_t kEvaluationBytes = 1 + 10 * 8 + 4 + 1;
inline constexpr std::size_t kCandidateBytes = 4 * 4 + 4 * 8 + kEvaluationBytes + 2 * 4;
inline constexpr std::size_t kMinRegionBytes = 4 * 4 + 3 * 8 + 4;

inline void write_point(cv::Point2d p, ByteWriter& w) {
  w.put<double>(p.x);
  w.put<double>(p.y);
}
inline cv::Point2d read_point(ByteReader& r) {
  const double u = r.get<double>();
  return {u, r.get<double>()};
}

inline void write_location(vision::LocationCoord c, ByteWriter& w) {
  w.put<std::int32_t>(c.contour);
  w.put<std::int32_t>(c.point);
}
inline vision::LocationCoord read_location(ByteReader& r) {
  vision::LocationCoord c;
  c.contour = r.get<std::int32_t>();
  c.point = r.get<std::int32_t>();
  return c;
}

inline void write_type(GraspType type, ByteWriter& w) { w.put<std::uint8_t>(type == GraspType::expansion ? 1 : 0); }
inline GraspType read_type(ByteReader& r) {
  const auto code = r.get<std::uint8_t>();
  if (code > 1) throw DecodeError("grasp type code " + std::to_string(code) + " (0 squeezing, 1 expansion)");
  return code == 1 ? GraspType::expansion : GraspType::squeezing;
}

inline void write_evaluation(const GraspEvaluation& e, ByteWriter& w) {
  write_type(e.type, w);
  for (double x : {e.alpha1_deg, e.alpha2_deg, e.beta1_deg, e.beta2_deg, e.gamma_px, e.opening_px, e.q_alpha, e.q_beta,
                   e.q_gamma, e.quality})
    w.put<double>(x);
  w.put<std::int32_t>(e.failing);
  w.put<std::uint8_t>(e.feasible ? 1 : 0);
}
inline void read_evaluation(ByteReader& r, GraspEvaluation& e) {
  e.type = read_type(r);
  for (double* x : {&e.alpha1_deg, &e.alpha2_deg, &e.beta1_deg, &e.beta2_deg, &e.gamma_px, &e.opening_px, &e.q_alpha,
                    &e.q_beta, &e.q_gamma, &e.quality})
    *x = r.get<double>();
  e.failing = r.get<std::int32_t>();
  if (e.failing < 0 || e.failing > 5) throw DecodeError("grasp evaluation with " + std::to_string(e.failing) + " failing tests of 5");
  e.feasible = r.get<std::uint8_t>() != 0;
}

// Refuses a count that the bytes left cannot hold, before anything is allocated for it.
inline std::uint32_t read_count(ByteReader& r, std::size_t min_bytes_each, const char* what) {
  const auto n = r.get<std::uint32_t>();
  if (n > r.remaining() / min_bytes_each)
    throw DecodeError(std::to_string(n) + " " + what + " in " + std::to_string(r.remaining()) + " bytes");
  return n;
}

inline void write_region(const RegionTrace& trace, ByteWriter& w) {
  const GraspRegion& g = trace.region;
  for (int x : {g.contour, g.first, g.count, g.centre}) w.put<std::int32_t>(x);
  write_point(g.inward_normal, w);
  w.put<double>(g.turn_deg);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(trace.points.size()));
  for (const cv::Point2d& p : trace.points) write_point(p, w);
}
inline void read_region(ByteReader& r, RegionTrace& trace) {
  GraspRegion& g = trace.region;
  for (int* x : {&g.contour, &g.first, &g.count, &g.centre}) *x = r.get<std::int32_t>();
  g.inward_normal = read_point(r);
  g.turn_deg = r.get<double>();
  const std::uint32_t n = read_count(r, 2 * sizeof(double), "grasp region points");
  if (g.count < 0 || n != static_cast<std::uint32_t>(g.count))
    throw DecodeError("grasp region of " + std::to_string(g.count) + " points carrying " + std::to_string(n));
  trace.points.resize(n);
  for (cv::Point2d& p : trace.points) p = read_point(r);
}

}  // namespace agarre::grasp::detail

template <>
struct agarre::PortTraits<agarre::grasp::SelectedGrasp> {
  static constexpr std::string_view name = "grasp.Grasp";
  static constexpr std::uint32_t version = 1;
  static void serialize(const agarre::grasp::SelectedGrasp& g, ByteWriter& w) {
    using namespace agarre::grasp::detail;
    write_location(g.location1, w);
    write_location(g.location2, w);
    for (const auto& rrp : {g.rrp1, g.rrp2})
      for (int x : {rrp.contour, rrp.ref, rrp.interp}) w.put<std::int32_t>(x);
    const agarre::grasp::RelativeLocation& rel = g.relative;
    for (double x : {rel.dist_c, rel.angle_w_imin_deg, rel.dist_gp1, rel.dist_gp2}) w.put<double>(x);
    w.put<std::uint8_t>(rel.crosses_max_axis ? 1 : 0);
    write_type(g.type, w);
    write_point(g.point1, w);
    write_point(g.point2, w);
    write_evaluation(g.evaluation, w);
    for (double x : {g.gripper.finger_width_px, g.gripper.min_opening_px, g.gripper.max_opening_px}) w.put<double>(x);
  }
  static void deserialize(ByteReader& r, agarre::grasp::SelectedGrasp& g) {
    using namespace agarre::grasp::detail;
    g.location1 = read_location(r);
    g.location2 = read_location(r);
    for (auto* rrp : {&g.rrp1, &g.rrp2})
      for (int* x : {&rrp->contour, &rrp->ref, &rrp->interp}) *x = r.get<std::int32_t>();
    agarre::grasp::RelativeLocation& rel = g.relative;
    for (double* x : {&rel.dist_c, &rel.angle_w_imin_deg, &rel.dist_gp1, &rel.dist_gp2}) *x = r.get<double>();
    rel.crosses_max_axis = r.get<std::uint8_t>() != 0;
    g.type = read_type(r);
    g.point1 = read_point(r);
    g.point2 = read_point(r);
    read_evaluation(r, g.evaluation);
    for (double* x : {&g.gripper.finger_width_px, &g.gripper.min_opening_px, &g.gripper.max_opening_px}) *x = r.get<double>();
  }
};

template <>
struct agarre::PortTraits<agarre::grasp::GraspCandidates> {
  static constexpr std::string_view name = "grasp.Candidates";
  static constexpr std::uint32_t version = 1;
  static void serialize(const agarre::grasp::GraspCandidates& c, ByteWriter& w) {
    using namespace agarre::grasp::detail;
    w.put<std::uint8_t>(static_cast<std::uint8_t>(c.status));
    w.put<std::uint32_t>(static_cast<std::uint32_t>(c.regions.size()));
    for (const auto& trace : c.regions) write_region(trace, w);
    w.put<std::uint32_t>(static_cast<std::uint32_t>(c.candidates.size()));
    for (const auto& k : c.candidates) {
      write_location(k.first, w);
      write_location(k.second, w);
      write_point(k.point1, w);
      write_point(k.point2, w);
      write_evaluation(k.evaluation, w);
      w.put<std::int32_t>(k.region1);
      w.put<std::int32_t>(k.region2);
    }
  }
  static void deserialize(ByteReader& r, agarre::grasp::GraspCandidates& c) {
    using namespace agarre::grasp::detail;
    const auto status = r.get<std::uint8_t>();
    if (status > static_cast<std::uint8_t>(agarre::grasp::SearchStatus::none_feasible))
      throw DecodeError("grasp search status code " + std::to_string(status));
    c.status = static_cast<agarre::grasp::SearchStatus>(status);
    c.regions.resize(read_count(r, kMinRegionBytes, "grasp regions"));
    for (auto& trace : c.regions) read_region(r, trace);
    c.candidates.resize(read_count(r, kCandidateBytes, "grasp candidates"));
    const int regions = static_cast<int>(c.regions.size());
    for (auto& k : c.candidates) {
      k.first = read_location(r);
      k.second = read_location(r);
      k.point1 = read_point(r);
      k.point2 = read_point(r);
      read_evaluation(r, k.evaluation);
      k.region1 = r.get<std::int32_t>();
      k.region2 = r.get<std::int32_t>();
      for (int index : {k.region1, k.region2})
        if (index < -1 || index >= regions)
          throw DecodeError("grasp candidate naming region " + std::to_string(index) + " of " + std::to_string(regions));
    }
  }
};
