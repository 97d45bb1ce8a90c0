// Tsai's intrinsics (table 4.1) and their relation to an OpenCV camera matrix.
#include "agarre/vision/intrinsics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace agarre::vision;

namespace {

CameraIntrinsics bench_camera() {
  CameraIntrinsics c;
  c.u0_px = 330;
  c.v0_px = 250;
  c.f_m = 0.006;
  c.ku = 1.2;
  c.kv = 1.0;
  c.du_m = 1e-5;
  c.dv_m = 1e-5;
  c.width_px = 640;
  c.height_px = 480;
  return c;
}

}  // namespace

TEST_CASE("F_u = f k_u and fx = F_u / d_u", "[intrinsics]") {
  const CameraIntrinsics c = bench_camera();
  // F_u = 0.006 m * 1.2 = 0.0072 m; fx = 0.0072 m / 1e-5 m = 720 px.
  CHECK(c.F_u_m() == Approx(0.0072));
  CHECK(c.F_v_m() == Approx(0.006));
  CHECK(c.fx_px() == Approx(720.0));
  CHECK(c.fy_px() == Approx(600.0));
  const Eigen::Matrix3d k = c.camera_matrix();
  CHECK(k(0, 0) == Approx(720.0));
  CHECK(k(1, 1) == Approx(600.0));
  CHECK(k(0, 2) == 330.0);
  CHECK(k(1, 2) == 250.0);
  CHECK(k(0, 1) == 0.0);
  CHECK(k(1, 0) == 0.0);
  CHECK(k.row(2) == Eigen::RowVector3d(0, 0, 1));
}

TEST_CASE("a camera centred on the image", "[intrinsics]") {
  const CameraIntrinsics c = CameraIntrinsics::centred(0.004, 6e-6, 640, 480);
  CHECK(c.u0_px == 319.5);  // pixel centres are integers: the centre of 0..639 is 319.5
  CHECK(c.v0_px == 239.5);
  CHECK(c.fx_px() == Approx(666.6666666667));
  CHECK(c.problems().empty());
}

TEST_CASE("pixels on the image", "[intrinsics]") {
  const CameraIntrinsics c = bench_camera();
  CHECK(c.contains({-0.5, -0.5}));
  CHECK(c.contains({639.49, 479.49}));
  CHECK_FALSE(c.contains({639.5, 100}));
  CHECK_FALSE(c.contains({100, 479.5}));
  CHECK_FALSE(c.contains({-0.51, 100}));
  CHECK_FALSE(c.contains({100, -0.51}));
  CHECK_FALSE(c.contains({std::nan(""), 100}));
}

TEST_CASE("normalised coordinates (eqs. 6.3-6.4) and back", "[intrinsics]") {
  const CameraIntrinsics c = bench_camera();
  // x = d_u (u - u0) / F_u = 1e-5 * (402 - 330) / 0.0072 = 0.1; y = 1e-5 * (190 - 250) / 0.006 = -0.1.
  const Eigen::Vector2d xy = c.normalised({402, 190});
  CHECK(xy.x() == Approx(0.1));
  CHECK(xy.y() == Approx(-0.1));
  const Pixel p = c.from_normalised(xy);
  CHECK(p.u_px == Approx(402));
  CHECK(p.v_px == Approx(190));
}

TEST_CASE("K to Tsai's parameters and back", "[intrinsics]") {
  Eigen::Matrix3d k;
  k << 652.5, 0, 318.25,  //
      0, 650.0, 241.75,   //
      0, 0, 1;
  const auto r = from_camera_matrix(k, 640, 480, {6e-6, 6e-6}, "camera_matrix");
  REQUIRE(r.errors.empty());
  REQUIRE(r.warnings.empty());
  REQUIRE(r.intrinsics);
  const CameraIntrinsics& c = *r.intrinsics;
  // Tsai's convention k_v = 1, so f = fy d_v = 650 * 6e-6 = 3.9 mm and k_u = fx d_u / f = 652.5 / 650.
  CHECK(c.kv == 1.0);
  CHECK(c.f_m == Approx(0.0039));
  CHECK(c.ku == Approx(652.5 / 650.0));
  CHECK(c.du_m == 6e-6);
  CHECK(c.dv_m == 6e-6);
  CHECK(c.width_px == 640);
  CHECK(c.height_px == 480);
  CHECK((c.camera_matrix() - k).cwiseAbs().maxCoeff() < 1e-10);
}

TEST_CASE("the pixel pitch changes f and k_u, never the camera matrix", "[intrinsics]") {
  Eigen::Matrix3d k;
  k << 800, 0, 400,  //
      0, 790, 300,   //
      0, 0, 1;
  const auto a = from_camera_matrix(k, 800, 600, {6e-6, 6e-6});
  const auto b = from_camera_matrix(k, 800, 600, {2e-6, 3e-6});
  REQUIRE(a.intrinsics);
  REQUIRE(b.intrinsics);
  CHECK(a.intrinsics->f_m != Approx(b.intrinsics->f_m));
  CHECK((a.intrinsics->camera_matrix() - b.intrinsics->camera_matrix()).cwiseAbs().maxCoeff() < 1e-10);
  CHECK(PixelPitch::nominal().du_m == 6e-6);
}

TEST_CASE("degenerate camera matrices are refused", "[intrinsics]") {
  Eigen::Matrix3d good;
  good << 600, 0, 320,  //
      0, 600, 240,      //
      0, 0, 1;
  Eigen::Matrix3d k = good;
  k(2, 2) = 2;
  CHECK(from_camera_matrix(k, 640, 480, {}, "K").errors ==
        std::vector<std::string>{"K last row is (0 0 2), expected (0 0 1)"});
  k = good;
  k(0, 0) = 0;
  CHECK(from_camera_matrix(k, 640, 480, {}, "K").errors ==
        std::vector<std::string>{"K fx (K[0][0]) must be positive, got 0"});
  k = good;
  k(1, 1) = -600;  // a mirrored v axis
  CHECK(from_camera_matrix(k, 640, 480, {}, "K").errors ==
        std::vector<std::string>{"K fy (K[1][1]) must be positive, got -600"});
  k = good;
  k(1, 0) = 3;
  CHECK(from_camera_matrix(k, 640, 480, {}, "K").errors == std::vector<std::string>{"K K[1][0] is 3, expected 0"});
  k = good;
  k(0, 2) = INFINITY;
  CHECK(from_camera_matrix(k, 640, 480, {}, "K").errors == std::vector<std::string>{"K has non-finite entries"});
  CHECK(from_camera_matrix(good, 0, 480, {}, "K").errors ==
        std::vector<std::string>{"image size must be positive, got 0x480"});
  CHECK(from_camera_matrix(good, 640, 480, {0, 6e-6}, "K").errors ==
        std::vector<std::string>{"pixel pitch must be positive, got 0 x 6e-06 m"});
  CHECK_FALSE(from_camera_matrix(good, 640, 480, {0, 6e-6}, "K").intrinsics);
}

TEST_CASE("skew is dropped with a warning", "[intrinsics]") {
  Eigen::Matrix3d k;
  k << 600, 0.5, 320,  //
      0, 600, 240,     //
      0, 0, 1;
  const auto r = from_camera_matrix(k, 640, 480, {}, "M1");
  REQUIRE(r.intrinsics);
  CHECK(r.warnings == std::vector<std::string>{"M1 skew K[0][1] = 0.5 is ignored: the model has rectangular pixels"});
  CHECK(r.intrinsics->camera_matrix()(0, 1) == 0.0);
}

TEST_CASE("problems() names every degenerate field", "[intrinsics]") {
  CHECK(CameraIntrinsics().problems() == std::vector<std::string>{
                                             "f_m must be positive and finite, got 0",
                                             "du_m must be positive and finite, got 0",
                                             "dv_m must be positive and finite, got 0",
                                             "width_px must be positive, got 0",
                                             "height_px must be positive, got 0",
                                         });
  CameraIntrinsics c = bench_camera();
  c.ku = -1;
  c.kv = std::nan("");
  c.u0_px = INFINITY;
  CHECK(c.problems() == std::vector<std::string>{
                            "u0_px must be finite, got inf",
                            "ku must be positive and finite, got -1",
                            "kv must be positive and finite, got nan",
                        });
  CHECK(bench_camera().problems().empty());
}
