// Port type of the control package: the target of the grasp execution, which the target
// generator (thesis §6.4) hands to the visual servo (§6.5), with its encoding for recordings.
//
//   control.Target v1   agarre::control::GraspTarget
//
// Encoding (little-endian, ByteWriter): u64 computation, u8 feasible (0 or 1), u32 point count
// (at most kMaxFeaturePoints), then per point  f64 left u, left v, right u, right v (px),
// f64 left depth, right depth (m); then the reasons as a string (u32 length, bytes). A count
// above the capacity, a feasibility code other than 0 and 1, or a length beyond the bytes left
// is refused (DecodeError) before anything is written into the value.
#pragma once

#include <cstdint>
#include <string>

#include "agarre/control/servo_target.hpp"
#include "agarre/port_type.hpp"

namespace agarre::control {

struct GraspTarget {
  // s* of the grasp points (pixels in both images) and their depths Z* in each camera frame, at
  // which the interaction matrix is evaluated (eq. 6.24); `servo.feasible` is the verdict of the
  // feasibility tests (§6.4.4).
  ServoTarget servo;
  // Why the target is infeasible: the tests' sentences joined by "; ". Empty when feasible.
  std::string reasons;
  // Which computation of the producer this target comes from (1, 2, ...). A held target keeps its
  // number; a new number is a new target, even one equal in value to the last.
  std::uint64_t computation = 0;
  friend bool operator==(const GraspTarget&, const GraspTarget&) = default;
};

}  // namespace agarre::control

template <>
struct agarre::PortTraits<agarre::control::GraspTarget> {
  static constexpr std::string_view name = "control.Target";
  static constexpr std::uint32_t version = 1;
  static void serialize(const agarre::control::GraspTarget& t, ByteWriter& w) {
    w.put<std::uint64_t>(t.computation);
    w.put<std::uint8_t>(t.servo.feasible ? 1 : 0);
    const int count = t.servo.point_count < 0 ? 0 : t.servo.point_count;
    w.put<std::uint32_t>(static_cast<std::uint32_t>(count));
    for (int i = 0; i < count && i < agarre::control::kMaxFeaturePoints; ++i) {
      const agarre::control::ServoTargetPoint& p = t.servo.points[static_cast<std::size_t>(i)];
      for (double x : {p.pixels.left.u_px, p.pixels.left.v_px, p.pixels.right.u_px, p.pixels.right.v_px, p.left_depth_m,
                       p.right_depth_m})
        w.put<double>(x);
    }
    w.put_string(t.reasons);
  }
  static void deserialize(ByteReader& r, agarre::control::GraspTarget& t) {
    const auto computation = r.get<std::uint64_t>();
    const auto feasible = r.get<std::uint8_t>();
    if (feasible > 1) throw DecodeError("control.Target feasibility code " + std::to_string(feasible) + " (0 or 1)");
    const auto count = r.get<std::uint32_t>();
    if (count > static_cast<std::uint32_t>(agarre::control::kMaxFeaturePoints))
      throw DecodeError("control.Target with " + std::to_string(count) + " points (at most " +
                        std::to_string(agarre::control::kMaxFeaturePoints) + ")");
    agarre::control::ServoTarget servo;  // points beyond the count stay zero, as when produced
    servo.point_count = static_cast<int>(count);
    servo.feasible = feasible == 1;
    for (std::uint32_t i = 0; i < count; ++i) {
      agarre::control::ServoTargetPoint& p = servo.points[i];
      for (double* x : {&p.pixels.left.u_px, &p.pixels.left.v_px, &p.pixels.right.u_px, &p.pixels.right.v_px,
                        &p.left_depth_m, &p.right_depth_m})
        *x = r.get<double>();
    }
    std::string reasons = r.get_string();
    t.computation = computation;
    t.servo = servo;
    t.reasons = std::move(reasons);
  }
};
