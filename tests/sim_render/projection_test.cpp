// The OpenGL projection lands a camera-frame point on exactly the pixel of vision::project().
#include <catch2/catch.hpp>
#include <random>

#include "agarre/sim/render_projection.hpp"
#include "agarre/vision/projection.hpp"
#include "test_scene.hpp"

namespace agarre::sim::test {

TEST_CASE("clip_from_camera agrees with vision::project, off-centre principal point included") {
  vision::CameraIntrinsics camera = head_camera(true);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> xy(-0.2, 0.2);
  std::uniform_real_distribution<double> z(0.05, 2.0);
  for (const double u0 : {camera.u0_px, 300.25}) {
    camera.u0_px = u0;
    camera.v0_px = u0 == 300.25 ? 250.75 : camera.v0_px;
    camera.ku = u0 == 300.25 ? 1.1 : 1.0;  // fx != fy
    const Eigen::Matrix4d m = clip_from_camera(camera, 0.005, 20.0);
    for (int i = 0; i < 100; ++i) {
      const Eigen::Vector3d p(xy(random), xy(random), z(random));
      const vision::Projection expected = vision::project(camera, p);
      const vision::Pixel got = pixel_from_clip(m * p.homogeneous(), camera.width_px, camera.height_px);
      CHECK(got.u_px == Approx(expected.pixel.u_px).margin(1e-9));
      CHECK(got.v_px == Approx(expected.pixel.v_px).margin(1e-9));
    }
    // The near and far planes go to NDC -1 and +1.
    const Eigen::Vector4d near = m * Eigen::Vector4d(0, 0, 0.005, 1);
    const Eigen::Vector4d far = m * Eigen::Vector4d(0, 0, 20.0, 1);
    CHECK(near.z() / near.w() == Approx(-1.0));
    CHECK(far.z() / far.w() == Approx(1.0));
  }
}

}  // namespace agarre::sim::test
