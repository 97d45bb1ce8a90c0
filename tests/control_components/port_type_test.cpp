// control.Target's encoding: a round trip gives the same value; corrupt bytes are refused with a
// DecodeError before anything is written into the value.
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include "agarre/control/port_types.hpp"

using namespace agarre;
using namespace agarre::control;
using Catch::Matchers::Contains;

namespace {

GraspTarget sample() {
  GraspTarget t;
  t.computation = 7;
  t.servo.point_count = 2;
  t.servo.feasible = false;
  t.servo.points[0] = {{{352.5, 439.25}, {152.5, 439.25}}, 0.2, 0.2};
  t.servo.points[1] = {{{486.0, 439.0}, {286.0, 439.0}}, 0.21, 0.205};
  t.reasons = "the grasp is 50 mm wide, wider than the landmark segment (40 mm, the gripper's largest opening)";
  return t;
}

std::vector<std::uint8_t> encode(const GraspTarget& t) {
  std::vector<std::uint8_t> bytes;
  ByteWriter w(bytes);
  PortTraits<GraspTarget>::serialize(t, w);
  return bytes;
}

GraspTarget decode(const std::vector<std::uint8_t>& bytes, GraspTarget into = {}) {
  ByteReader r(bytes.data(), bytes.size());
  PortTraits<GraspTarget>::deserialize(r, into);
  return into;
}

}  // namespace

TEST_CASE("control.Target round-trips through its encoding", "[port]") {
  CHECK(type_tag<GraspTarget>().name == "control.Target");
  CHECK(type_tag<GraspTarget>().version == 1);
  const GraspTarget t = sample();
  const std::vector<std::uint8_t> bytes = encode(t);
  CHECK(bytes.size() == 8 + 1 + 4 + 2 * 6 * 8 + 4 + t.reasons.size());
  CHECK(decode(bytes) == t);
  // Decoding into a value with more points leaves none of them behind.
  GraspTarget bigger = sample();
  bigger.servo.point_count = 4;
  bigger.servo.points[3].left_depth_m = 1.0;
  CHECK(decode(bytes, bigger) == t);
  CHECK(decode(encode(GraspTarget{})) == GraspTarget{});
}

TEST_CASE("control.Target refuses corrupt bytes", "[port]") {
  const std::vector<std::uint8_t> good = encode(sample());
  std::vector<std::uint8_t> bytes = good;
  bytes[8] = 2;  // feasibility code
  CHECK_THROWS_AS(decode(bytes), DecodeError);
  CHECK_THROWS_WITH(decode(bytes), Contains("feasibility code 2"));
  bytes = good;
  bytes[9] = 9;  // point count, little-endian u32
  CHECK_THROWS_WITH(decode(bytes), Contains("9 points (at most 8)"));
  bytes = good;
  bytes[12] = 0x80;
  CHECK_THROWS_AS(decode(bytes), DecodeError);
  // Truncated anywhere: refused, and the value is left as it was.
  for (std::size_t n : {std::size_t{0}, std::size_t{5}, std::size_t{20}, good.size() - 1}) {
    INFO("first " << n << " bytes");
    const std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    GraspTarget kept = sample();
    kept.computation = 99;
    ByteReader r(cut.data(), cut.size());
    CHECK_THROWS_AS(PortTraits<GraspTarget>::deserialize(r, kept), DecodeError);
    CHECK(kept.computation == 99);
  }
  // A reasons length beyond the bytes left.
  bytes = good;
  bytes[good.size() - sample().reasons.size() - 1] = 0x7f;
  CHECK_THROWS_AS(decode(bytes), DecodeError);
}
