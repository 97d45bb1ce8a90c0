// The landmark segment (thesis §6.4.1, figure 6.1) recovered in 3D in each camera frame from
// its image description, and the cases where it cannot be.
#include <catch2/catch.hpp>

#include "agarre/control/landmark_segment.hpp"
#include "target_scene.hpp"

using namespace agarre;
using namespace agarre::control;
using Catch::Matchers::Contains;

namespace {

void check_vector(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance = 1e-12) {
  INFO("actual (" << actual.transpose() << "), expected (" << expected.transpose() << ")");
  CHECK((actual - expected).norm() < tolerance);
}

}  // namespace

TEST_CASE("the scene's landmark in the left and right camera frames (figure 6.1)") {
  const LandmarkImage image = testing::scene_landmark();
  // u = 319.5 + 666.67 X / Z: P_ln1 (0.01, 0.06, 0.2) -> (352.83, 439.5) left, (152.83, 439.5) right.
  CHECK(image.left[0].u_px == Approx(319.5 + 2000.0 / 3.0 * 0.05));
  CHECK(image.left[0].v_px == Approx(439.5));
  CHECK(image.right[0].u_px == Approx(319.5 + 2000.0 / 3.0 * -0.25));

  const LandmarkRecovery left = recover_landmark(testing::sim_head(), image, vision::CameraSide::left);
  REQUIRE(left.segment);
  const LandmarkSegment& l = *left.segment;
  check_vector(l.p1_m, {0.01, 0.06, 0.2});
  check_vector(l.p2_m, {0.05, 0.06, 0.2});
  check_vector(l.centre_m, {0.03, 0.06, 0.2});
  CHECK(l.length_m == Approx(0.04).epsilon(1e-12));
  check_vector(l.direction, {1, 0, 0});
  check_vector(l.normal, {0, -1, 0});  // away from the bottom border: up the image
  CHECK(l.handedness() == -1);
  CHECK(l.depth_m() == Approx(0.2));

  const LandmarkRecovery right = recover_landmark(testing::sim_head(), image, vision::CameraSide::right);
  REQUIRE(right.segment);
  check_vector(right.segment->p1_m, {-0.05, 0.06, 0.2});  // X^r = X^l - b
  check_vector(right.segment->normal, {0, -1, 0});
  CHECK(right.segment->length_m == Approx(0.04).epsilon(1e-12));
}

TEST_CASE("the free-space normal points away from the finger border") {
  LandmarkImage image = testing::landmark_image({0.01, -0.06, 0.2}, {0.05, -0.06, 0.2}, ImageBorder::top);
  auto r = recover_landmark(testing::sim_head(), image, vision::CameraSide::left);
  REQUIRE(r.segment);
  check_vector(r.segment->normal, {0, 1, 0});
  CHECK(r.segment->handedness() == 1);

  image = testing::landmark_image({0.08, -0.02, 0.2}, {0.08, 0.03, 0.2}, ImageBorder::right);
  r = recover_landmark(testing::sim_head(), image, vision::CameraSide::left);
  REQUIRE(r.segment);
  check_vector(r.segment->normal, {-1, 0, 0});
}

TEST_CASE("extrema at different depths are put on the mean depth, on their lines of sight") {
  const LandmarkImage image = testing::landmark_image({0.01, 0.06, 0.19}, {0.05, 0.06, 0.21});
  const auto r = recover_landmark(testing::sim_head(), image, vision::CameraSide::left);
  REQUIRE(r.segment);
  CHECK(r.segment->p1_m.z() == Approx(0.2));
  CHECK(r.segment->p2_m.z() == Approx(0.2));
  CHECK(r.segment->direction.z() == 0.0);
  check_vector(r.segment->p1_m, {0.01 * 0.2 / 0.19, 0.06 * 0.2 / 0.19, 0.2}, 1e-12);
}

TEST_CASE("a landmark that cannot be recovered says why") {
  const vision::StereoHead& head = testing::sim_head();
  LandmarkImage swapped = testing::scene_landmark();
  std::swap(swapped.left, swapped.right);
  CHECK_THAT(recover_landmark(head, swapped, vision::CameraSide::left).error,
             Contains("landmark extremum 1 cannot be reconstructed: negative disparity"));

  LandmarkImage point = testing::scene_landmark();
  point.left[1] = point.left[0];
  point.right[1] = point.right[0];
  CHECK_THAT(recover_landmark(head, point, vision::CameraSide::left).error, Contains("extrema coincide"));

  const LandmarkImage towards = testing::landmark_image({0.03, 0.02, 0.2}, {0.03, 0.07, 0.2}, ImageBorder::bottom);
  CHECK_THAT(recover_landmark(head, towards, vision::CameraSide::left).error,
             Contains("runs towards the bottom border"));

  LandmarkImage off = testing::scene_landmark();
  off.left[0].v_px = 900;
  CHECK_THAT(recover_landmark(head, off, vision::CameraSide::right).error, Contains("left pixel outside the left image"));
}
