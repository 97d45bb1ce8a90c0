// Projection (eqs. 4.14-4.15) and reconstruction (eqs. 4.6-4.8), against each other and against
// a hand-computed example.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "agarre/vision/projection.hpp"
#include "agarre/vision/reconstruction.hpp"

using namespace agarre::vision;

namespace {

// f = 6 mm, 10 µm square pixels, k_u = k_v = 1: fx = fy = F_u / d_u = 0.006 / 1e-5 = 600 px.
// The right camera's principal point is 10 px to the right of the left one's.
StereoHead hand_head() {
  StereoHead h;
  h.left.u0_px = 320;
  h.left.v0_px = 240;
  h.left.f_m = 0.006;
  h.left.du_m = 1e-5;
  h.left.dv_m = 1e-5;
  h.left.width_px = 640;
  h.left.height_px = 480;
  h.right = h.left;
  h.right.u0_px = 330;
  h.baseline_m = 0.1;
  return h;
}

bool near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  return (a - b).cwiseAbs().maxCoeff() <= tol;
}

}  // namespace

TEST_CASE("hand-computed stereo example", "[reconstruction][projection]") {
  const StereoHead h = hand_head();
  REQUIRE(h.problems().empty());

  // P^l = (0.05, -0.02, 1.0) m. Right frame (eq. 4.5): P^r = P^l - (b, 0, 0) = (-0.05, -0.02, 1.0).
  const Eigen::Vector3d p_left(0.05, -0.02, 1.0);
  // u^l = u0^l + F_u X / (d_u Z) = 320 + 600 * 0.05 / 1.0   = 350
  // v^l = v0^l + F_v Y / (d_v Z) = 240 + 600 * -0.02 / 1.0  = 228
  // u^r = u0^r + 600 * -0.05 / 1.0 = 330 - 30 = 300
  // v^r = 240 + 600 * -0.02 = 228
  const StereoProjection s = project_stereo(h, p_left, CameraSide::left);
  REQUIRE(s.ok());
  CHECK(s.left.pixel.u_px == Approx(350));
  CHECK(s.left.pixel.v_px == Approx(228));
  CHECK(s.right.pixel.u_px == Approx(300));
  CHECK(s.right.pixel.v_px == Approx(228));

  // d = (u^l - u0^l) - (u^r - u0^r) = (350 - 320) - (300 - 330) = 30 + 30 = 60 px
  // Z = b F_u / (d_u d) = 0.1 * 0.006 / (1e-5 * 60) = 0.0006 / 0.0006 = 1.0 m          (4.6)
  // X^l = Z d_u (u^l - u0^l) / F_u = 1.0 * 1e-5 * 30 / 0.006 = 0.05 m                  (4.7)
  // Y^l = Z d_v (v^l - v0^l) / F_v = 1.0 * 1e-5 * -12 / 0.006 = -0.02 m                (4.8)
  const Reconstruction l = reconstruct(h, {350, 228}, {300, 228}, CameraSide::left);
  REQUIRE(l.ok());
  CHECK(l.disparity_px == 60.0);
  CHECK(l.vertical_disparity_px == 0.0);
  CHECK(l.point_m.x() == Approx(0.05));
  CHECK(l.point_m.y() == Approx(-0.02));
  CHECK(l.point_m.z() == Approx(1.0));

  // In the right camera's frame: same Z; X^r = 1.0 * 1e-5 * (300 - 330) / 0.006 = -0.05 m.
  const Reconstruction r = reconstruct(h, {350, 228}, {300, 228}, CameraSide::right);
  REQUIRE(r.ok());
  CHECK(r.point_m.x() == Approx(-0.05));
  CHECK(r.point_m.y() == Approx(-0.02));
  CHECK(r.point_m.z() == Approx(1.0));

  // Eqs. 4.16-4.17 (identical cameras): u^r - u0^r = (u^l - u0^l) - F_u b / (d_u Z) = 30 - 600 * 0.1 = -30.
  CHECK((s.right.pixel.u_px - h.right.u0_px) ==
        Approx((s.left.pixel.u_px - h.left.u0_px) - h.right.fx_px() * h.baseline_m / p_left.z()));
}

TEST_CASE("hand-computed projection with non-square pixels", "[projection]") {
  CameraIntrinsics c = hand_head().left;
  c.ku = 1.2;  // F_u = 0.0072 m, fx = 720 px
  // u = 320 + 0.0072 * 0.1 / (1e-5 * 2.0) = 320 + 36 = 356;  v = 240 + 0.006 * 0.3 / (1e-5 * 2.0) = 240 + 90 = 330
  const Projection p = project(c, {0.1, 0.3, 2.0});
  REQUIRE(p.ok());
  CHECK(p.pixel.u_px == Approx(356));
  CHECK(p.pixel.v_px == Approx(330));
}

TEST_CASE("reconstruct(project(P)) == P for points in front of the head", "[reconstruction][projection]") {
  StereoHead bench = hand_head();
  bench.left.ku = bench.right.ku = 1.2;
  bench.right.v0_px = 236.5;
  StereoHead sim;
  sim.left = CameraIntrinsics::centred(0.004, 6e-6, 640, 480);
  sim.right = sim.left;
  sim.baseline_m = 0.06;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> x(-0.4, 0.4), y(-0.3, 0.3), z(0.15, 2.0);
  for (const StereoHead* head : {&bench, &sim}) {
    int checked = 0;
    while (checked < 2000) {
      const Eigen::Vector3d p_left(x(rng), y(rng), z(rng));
      const StereoProjection s = project_stereo(*head, p_left, CameraSide::left);
      if (!s.ok()) continue;  // off one of the images
      ++checked;
      const Reconstruction l = reconstruct(*head, s.left.pixel, s.right.pixel, CameraSide::left);
      const Reconstruction r = reconstruct(*head, s.left.pixel, s.right.pixel, CameraSide::right);
      REQUIRE(l.ok());
      REQUIRE(r.ok());
      REQUIRE(near(l.point_m, p_left, 1e-9));
      REQUIRE(near(r.point_m, head->transfer(p_left, CameraSide::left, CameraSide::right), 1e-9));
      REQUIRE(std::abs(l.vertical_disparity_px) < 1e-9);
    }
  }
}

TEST_CASE("project(reconstruct(p)) == p for correspondences on the epipolar line", "[reconstruction][projection]") {
  const StereoHead h = hand_head();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 639), v(0, 479), d(1, 300);
  for (int i = 0; i < 2000; ++i) {
    const Pixel left{u(rng), v(rng)};
    const Pixel right{left.u_px - h.left.u0_px + h.right.u0_px - d(rng), left.v_px};
    if (!h.right.contains(right)) continue;
    const Reconstruction l = reconstruct(h, left, right, CameraSide::left);
    REQUIRE(l.ok());
    const StereoProjection s = project_stereo(h, l.point_m, CameraSide::left);
    REQUIRE(s.left.pixel.u_px == Approx(left.u_px).margin(1e-9));
    REQUIRE(s.left.pixel.v_px == Approx(left.v_px).margin(1e-9));
    REQUIRE(s.right.pixel.u_px == Approx(right.u_px).margin(1e-9));
    REQUIRE(s.right.pixel.v_px == Approx(right.v_px).margin(1e-9));
  }
}

TEST_CASE("projection status", "[projection]") {
  const CameraIntrinsics c = hand_head().left;
  CHECK(project(c, {0, 0, 1}).status == ProjectionStatus::ok);
  CHECK(project(c, {0, 0, -1}).status == ProjectionStatus::behind_camera);
  CHECK(project(c, {0.1, 0, 0}).status == ProjectionStatus::behind_camera);
  CHECK_FALSE(project(c, {0.1, 0, 0}).has_pixel());
  CHECK(project(c, {0, std::nan(""), 1}).status == ProjectionStatus::non_finite_input);
  CHECK(project(c, {0, 0, INFINITY}).status == ProjectionStatus::non_finite_input);
  // u = 320 + 600 * 1 / 1 = 920: off the 640 px wide image, but still a pixel.
  const Projection off = project(c, {1, 0, 1});
  CHECK(off.status == ProjectionStatus::outside_image);
  CHECK(off.has_pixel());
  CHECK(off.pixel.u_px == Approx(920));
  CHECK(std::string(to_string(ProjectionStatus::behind_camera)) == "behind the camera (Z <= 0)");
}

TEST_CASE("reconstruction refuses degenerate correspondences", "[reconstruction]") {
  const StereoHead h = hand_head();
  // Zero disparity: u^l - u0^l = u^r - u0^r (350 - 320 = 360 - 330).
  const Reconstruction zero = reconstruct(h, {350, 228}, {360, 228}, CameraSide::left);
  CHECK(zero.status == ReconstructionStatus::zero_disparity);
  CHECK(zero.disparity_px == 0.0);
  CHECK_FALSE(zero.ok());
  // Negative disparity: the right image point is to the right of where a point at infinity would be.
  const Reconstruction negative = reconstruct(h, {350, 228}, {370, 228}, CameraSide::left);
  CHECK(negative.status == ReconstructionStatus::negative_disparity);
  CHECK(negative.disparity_px == -10.0);
  CHECK(negative.point_m == Eigen::Vector3d::Zero());
  CHECK(reconstruct(h, {-1, 228}, {300, 228}, CameraSide::left).status == ReconstructionStatus::outside_left_image);
  CHECK(reconstruct(h, {350, 480}, {300, 228}, CameraSide::left).status == ReconstructionStatus::outside_left_image);
  CHECK(reconstruct(h, {350, 228}, {640, 228}, CameraSide::right).status == ReconstructionStatus::outside_right_image);
  CHECK(reconstruct(h, {350, 228}, {300, -0.6}, CameraSide::right).status == ReconstructionStatus::outside_right_image);
  CHECK(reconstruct(h, {std::nan(""), 228}, {300, 228}, CameraSide::left).status ==
        ReconstructionStatus::non_finite_input);
  CHECK(reconstruct(h, {350, 228}, {300, -INFINITY}, CameraSide::left).status ==
        ReconstructionStatus::non_finite_input);
  CHECK(std::string(to_string(ReconstructionStatus::negative_disparity)) ==
        "negative disparity (wrong match or swapped images)");
}

TEST_CASE("the vertical disparity of a correspondence is reported", "[reconstruction]") {
  const StereoHead h = hand_head();
  const Reconstruction r = reconstruct(h, {350, 228}, {300, 231}, CameraSide::left);
  REQUIRE(r.ok());
  CHECK(r.vertical_disparity_px == -3.0);
  // Eq. 4.8 uses each camera's own v: Y^l from v^l, Y^r from v^r.
  CHECK(r.point_m.y() == Approx(-0.02));
  CHECK(reconstruct(h, {350, 228}, {300, 231}, CameraSide::right).point_m.y() == Approx(1.0 * 1e-5 * -9 / 0.006));
}
