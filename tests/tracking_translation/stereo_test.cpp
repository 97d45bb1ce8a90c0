// External (stereo) grasp tracking (thesis §5.3, §5.4, table 5.13): a planar object parallel to
// the image planes of the simulated head, rendered by the synthetic stereo views; the grasp found
// in one image translated to the other and reconstructed (eqs. 4.6-4.8), against ground truth.
#include <cstdio>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/tracking/bspline_translator.hpp"
#include "agarre/tracking/homography_translator.hpp"
#include "agarre/tracking/moments_translator.hpp"
#include "agarre/tracking/stereo_translation.hpp"
#include "agarre/vision/planar_view.hpp"
#include "agarre/vision/simulated_stereo_head.hpp"
#include "scenes.hpp"

namespace agarre::tracking::test {

namespace {

constexpr double depth_m = 0.45;

struct StereoScene {
  vision::StereoHead head = vision::simulated_stereo_head();
  vision::Silhouette silhouette;
  cv::Matx33d left_from_silhouette, right_from_silhouette;
  vision::ObjectDescription left, right;
};

cv::Matx33d homogeneous(const cv::Matx23d& a) {
  return {a(0, 0), a(0, 1), a(0, 2), a(1, 0), a(1, 1), a(1, 2), 0, 0, 1};
}

vision::ObjectDescription render(const StereoScene& scene, const cv::Matx23d& map, int seed) {
  vision::Appearance appearance;
  appearance.noise_sigma = 8.0;
  vision::PlanarViewRenderer renderer(scene.silhouette, {640, 480}, appearance);
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  cv::Mat image;
  renderer.render(map, {}, rng, image);
  return describe(image > 130);
}

StereoScene scene(const cv::Mat& mask, const vision::PlanarPose& pose) {
  StereoScene s;
  auto silhouette = vision::silhouette_from_mask(mask, 0.09, 0.0002);
  REQUIRE(silhouette);
  s.silhouette = *silhouette;
  const auto left = vision::silhouette_to_image(s.head, vision::CameraSide::left, s.silhouette, pose, depth_m);
  const auto right = vision::silhouette_to_image(s.head, vision::CameraSide::right, s.silhouette, pose, depth_m);
  REQUIRE(left);
  REQUIRE(right);
  s.left_from_silhouette = homogeneous(*left);
  s.right_from_silhouette = homogeneous(*right);
  s.left = render(s, *left, 3);
  s.right = render(s, *right, 4);
  return s;
}

// The point of the plane Z = depth seen at this pixel of the left camera.
Eigen::Vector3d on_plane(const vision::StereoHead& head, cv::Point2d left_pixel) {
  const Eigen::Vector2d xy = head.left.normalised({left_pixel.x, left_pixel.y});
  return {xy.x() * depth_m, xy.y() * depth_m, depth_m};
}

}  // namespace

TEST_CASE("stereo: the left grasp translated to the right image and reconstructed matches ground truth",
          "[stereo]") {
  const StereoScene s = scene(plate_mask(), {0.01, -0.005, 0.4});
  const grasp::GraspDescription left_grasp = best_grasp(s.left);
  const cv::Matx33d right_from_left = s.right_from_silhouette * s.left_from_silhouette.inv();
  MomentsTranslator moments;
  HomographyTranslator homography;
  BSplineTranslator bspline;
  for (GraspTranslator* translator : {static_cast<GraspTranslator*>(&moments), static_cast<GraspTranslator*>(&homography),
                                      static_cast<GraspTranslator*>(&bspline)}) {
    INFO(translator->name());
    const StereoGrasp stereo = translate_stereo(*translator, s.head, vision::CameraSide::left, left_grasp, s.right);
    REQUIRE(stereo.other.ok());
    const double pixel_error =
        point_error({stereo.other.grasp->point1(), stereo.other.grasp->point2()},
                    {apply(right_from_left, left_grasp.point1()), apply(right_from_left, left_grasp.point2())});
    REQUIRE(stereo.point1.ok());
    REQUIRE(stereo.point2.ok());
    const double error1_mm = (stereo.point1.point_m - on_plane(s.head, left_grasp.point1())).norm() * 1e3;
    const double error2_mm = (stereo.point2.point_m - on_plane(s.head, left_grasp.point2())).norm() * 1e3;
    std::printf("stereo, %s: right-image error %.2f px, 3D error %.2f mm, %.2f mm (depth %.0f mm)\n",
                std::string(translator->name()).c_str(), pixel_error, error1_mm, error2_mm, depth_m * 1e3);
    CHECK(pixel_error < 2.5);
    // 1 px of disparity at 0.45 m with f = 667 px and b = 6 cm is 5 mm of depth.
    CHECK(std::max(error1_mm, error2_mm) < 15.0);
  }
}

TEST_CASE("stereo: the reference side is a parameter; a right-side grasp goes to the left image", "[stereo]") {
  const StereoScene s = scene(plate_mask(), {-0.01, 0.0, -0.3});
  const grasp::GraspDescription right_grasp = best_grasp(s.right);
  MomentsTranslator moments;
  const StereoGrasp stereo = translate_stereo(moments, s.head, vision::CameraSide::right, right_grasp, s.left);
  REQUIRE(stereo.other.ok());
  const cv::Matx33d left_from_right = s.left_from_silhouette * s.right_from_silhouette.inv();
  CHECK(point_error({stereo.other.grasp->point1(), stereo.other.grasp->point2()},
                    {apply(left_from_right, right_grasp.point1()), apply(left_from_right, right_grasp.point2())}) <
        2.5);
  REQUIRE(stereo.point1.ok());
  CHECK(stereo.point1.disparity_px > 0.0);  // left and right were passed the right way round
  CHECK(std::abs(stereo.point1.point_m.z() - depth_m) < 0.015);
}

}  // namespace agarre::tracking::test
