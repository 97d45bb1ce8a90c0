// The grasp port types travel into recordings: a value decodes to what was encoded, and a
// truncated or corrupt encoding is refused with DecodeError before anything large is allocated.
#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>

#include "agarre/grasp/grasp_search.hpp"
#include "agarre/grasp/port_types.hpp"
#include "grasp_fixture.hpp"

namespace {
using namespace agarre;
using namespace agarre::grasp;

template <class T>
std::vector<std::uint8_t> encode(const T& value) {
  std::vector<std::uint8_t> bytes;
  ByteWriter w(bytes);
  PortTraits<T>::serialize(value, w);
  return bytes;
}

template <class T>
T decode(const std::vector<std::uint8_t>& bytes) {
  ByteReader r(bytes.data(), bytes.size());
  T value;
  PortTraits<T>::deserialize(r, value);
  return value;
}

// A plate with a hole: squeezing and expansion candidates, regions on both contours.
struct Searched {
  vision::ObjectDescription object;
  SearchResult result;
  GraspCandidates candidates;
  SelectedGrasp grasp;
};

Searched searched_plate() {
  cv::Mat binary(400, 400, CV_8UC1, cv::Scalar(0));
  cv::rectangle(binary, cv::Rect(60, 100, 260, 160), cv::Scalar(255), cv::FILLED);
  cv::rectangle(binary, cv::Rect(140, 150, 100, 60), cv::Scalar(0), cv::FILLED);
  Searched s{grasp::test::describe(binary), {}, {}, {}};
  GraspSearcher searcher;
  REQUIRE(searcher.search(s.object, s.result) == SearchStatus::ok);
  collect_candidates(s.object, s.result, s.candidates);
  summarize(*s.result.best, s.result.candidates.front().evaluation, s.grasp);
  return s;
}

void check_same(const GraspEvaluation& a, const GraspEvaluation& b) {
  CHECK(a.type == b.type);
  CHECK(a.alpha1_deg == b.alpha1_deg);
  CHECK(a.alpha2_deg == b.alpha2_deg);
  CHECK(a.beta1_deg == b.beta1_deg);
  CHECK(a.beta2_deg == b.beta2_deg);
  CHECK(a.gamma_px == b.gamma_px);
  CHECK(a.opening_px == b.opening_px);
  CHECK(a.q_alpha == b.q_alpha);
  CHECK(a.q_beta == b.q_beta);
  CHECK(a.q_gamma == b.q_gamma);
  CHECK(a.quality == b.quality);
  CHECK(a.failing == b.failing);
  CHECK(a.feasible == b.feasible);
}

template <class T>
void check_every_truncation_refused(const std::vector<std::uint8_t>& bytes) {
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    INFO("truncated to " << n << " of " << bytes.size() << " bytes");
    const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
    CHECK_THROWS_AS(decode<T>(cut), DecodeError);
  }
}

}  // namespace

TEST_CASE("a selected grasp decodes to the grasp that was encoded", "[ports]") {
  const Searched s = searched_plate();
  const SelectedGrasp back = decode<SelectedGrasp>(encode(s.grasp));
  CHECK(back.location1 == s.grasp.location1);
  CHECK(back.location2 == s.grasp.location2);
  CHECK(back.rrp1 == s.grasp.rrp1);
  CHECK(back.rrp2 == s.grasp.rrp2);
  CHECK(back.relative.dist_c == s.grasp.relative.dist_c);
  CHECK(back.relative.angle_w_imin_deg == s.grasp.relative.angle_w_imin_deg);
  CHECK(back.relative.dist_gp1 == s.grasp.relative.dist_gp1);
  CHECK(back.relative.dist_gp2 == s.grasp.relative.dist_gp2);
  CHECK(back.relative.crosses_max_axis == s.grasp.relative.crosses_max_axis);
  CHECK(back.type == s.grasp.type);
  CHECK(back.point1 == s.grasp.point1);
  CHECK(back.point2 == s.grasp.point2);
  check_same(back.evaluation, s.grasp.evaluation);
  CHECK(back.gripper == s.grasp.gripper);
  // The description rebuilt from the decoded location coordinates and the object is the grasp.
  const auto rebuilt = GraspDescription::from_location(s.object, back.gripper, back.location1, back.location2);
  REQUIRE(rebuilt);
  CHECK(rebuilt->point1() == s.grasp.point1);
  CHECK(rebuilt->rrp2() == s.grasp.rrp2);
}

TEST_CASE("the candidates decode to the candidates and regions that were encoded", "[ports]") {
  const Searched s = searched_plate();
  bool expansion = false;
  for (const GraspCandidate& c : s.candidates.candidates) expansion |= c.evaluation.type == GraspType::expansion;
  CHECK(expansion);  // the hole gives expansion grasps: both types travel
  const GraspCandidates back = decode<GraspCandidates>(encode(s.candidates));
  CHECK(back.status == s.candidates.status);
  REQUIRE(back.regions.size() == s.candidates.regions.size());
  for (std::size_t r = 0; r < back.regions.size(); ++r) {
    const GraspRegion& a = back.regions[r].region;
    const GraspRegion& b = s.candidates.regions[r].region;
    CHECK(a.contour == b.contour);
    CHECK(a.first == b.first);
    CHECK(a.count == b.count);
    CHECK(a.centre == b.centre);
    CHECK(a.inward_normal == b.inward_normal);
    CHECK(a.turn_deg == b.turn_deg);
    CHECK(back.regions[r].points == s.candidates.regions[r].points);
  }
  REQUIRE(back.candidates.size() == s.candidates.candidates.size());
  for (std::size_t i = 0; i < back.candidates.size(); ++i) {
    const GraspCandidate& a = back.candidates[i];
    const GraspCandidate& b = s.candidates.candidates[i];
    CHECK(a.first == b.first);
    CHECK(a.second == b.second);
    CHECK(a.point1 == b.point1);
    CHECK(a.point2 == b.point2);
    CHECK(a.region1 == b.region1);
    CHECK(a.region2 == b.region2);
    check_same(a.evaluation, b.evaluation);
  }
  // Empty candidates (a triangle's search) travel too.
  GraspCandidates none;
  none.status = SearchStatus::no_compatible_pair;
  const GraspCandidates back_none = decode<GraspCandidates>(encode(none));
  CHECK(back_none.status == SearchStatus::no_compatible_pair);
  CHECK(back_none.candidates.empty());
}

TEST_CASE("truncated grasp encodings are refused", "[ports]") {
  const Searched s = searched_plate();
  check_every_truncation_refused<SelectedGrasp>(encode(s.grasp));
  GraspCandidates small = s.candidates;  // a few regions and candidates keep the loop short
  small.regions.resize(2);
  small.candidates.resize(1);
  small.candidates[0].region1 = 0;
  small.candidates[0].region2 = 1;
  check_every_truncation_refused<GraspCandidates>(encode(small));
}

TEST_CASE("corrupt grasp encodings are refused before anything large is allocated", "[ports]") {
  const Searched s = searched_plate();
  GraspCandidates small = s.candidates;
  small.regions.resize(1);
  small.candidates.resize(1);
  small.candidates[0].region1 = 0;
  small.candidates[0].region2 = 0;
  const std::vector<std::uint8_t> good = encode(small);
  REQUIRE_NOTHROW(decode<GraspCandidates>(good));
  const auto with_u32_at = [&](std::size_t offset, std::uint32_t value) {
    std::vector<std::uint8_t> bytes = good;
    std::memcpy(bytes.data() + offset, &value, sizeof value);
    return bytes;
  };
  const std::size_t region_count_at = 1;
  const std::size_t point_count_at = region_count_at + 4 + 4 * 4 + 3 * 8;
  const std::size_t candidate_count_at = point_count_at + 4 + small.regions[0].points.size() * 16;
  SECTION("a huge region count") {
    CHECK_THROWS_WITH(decode<GraspCandidates>(with_u32_at(region_count_at, 0xFFFFFFFFu)), Catch::Contains("grasp regions"));
  }
  SECTION("a huge point count") {
    CHECK_THROWS_AS(decode<GraspCandidates>(with_u32_at(point_count_at, 0xFFFFFFF0u)), DecodeError);
  }
  SECTION("a point count other than the region's") {
    CHECK_THROWS_WITH(decode<GraspCandidates>(with_u32_at(point_count_at, 1)), Catch::Contains("grasp region of"));
  }
  SECTION("a huge candidate count") {
    CHECK_THROWS_WITH(decode<GraspCandidates>(with_u32_at(candidate_count_at, 0x7FFFFFFFu)),
                      Catch::Contains("grasp candidates"));
  }
  SECTION("a candidate naming a region that is not there") {
    const std::size_t region1_at = good.size() - 8;
    CHECK_THROWS_WITH(decode<GraspCandidates>(with_u32_at(region1_at, 5)), Catch::Contains("region 5 of 1"));
  }
  SECTION("an unknown status") {
    std::vector<std::uint8_t> bytes = good;
    bytes[0] = 9;
    CHECK_THROWS_WITH(decode<GraspCandidates>(bytes), Catch::Contains("status code 9"));
  }
  SECTION("an unknown grasp type in a selected grasp") {
    std::vector<std::uint8_t> bytes = encode(s.grasp);
    const std::size_t type_at = 4 * 4 + 6 * 4 + 4 * 8 + 1;
    bytes[type_at] = 7;
    CHECK_THROWS_WITH(decode<SelectedGrasp>(bytes), Catch::Contains("grasp type code 7"));
  }
}
