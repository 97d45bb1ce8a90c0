// External (stereo) grasp tracking (thesis §5.3, §5.4, table 5.13): a planar object parallel to
// the image planes of the simulated head, rendered by the synthetic stereo views; the grasp found
// in one image translated to the other and reconstructed (eqs. 4.6-4.8), against ground truth.
#include <cstdio>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/tracking/bspline_translator.hpp"
#include "agarre/tracking/contour_snapping.hpp"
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

namespace {

// A translator that carries the grasp a fixed turn about the new object's centroid: what a
// translation does with a disk, whose turn its contour does not show.
class TurningTranslator final : public GraspTranslator {
 public:
  explicit TurningTranslator(double turn_deg) : turn_rad_(turn_deg * CV_PI / 180.0) {}
  std::string_view name() const override { return "turning"; }
  TranslationResult translate(const grasp::GraspDescription& grasp, const vision::ObjectDescription& object) override {
    const cv::Point2d from = grasp.object().moments.centroid, to = object.moments.centroid;
    const auto carry = [&](cv::Point2d p) {
      const cv::Point2d d = p - from;
      return to + cv::Point2d(std::cos(turn_rad_) * d.x - std::sin(turn_rad_) * d.y,
                              std::sin(turn_rad_) * d.x + std::cos(turn_rad_) * d.y);
    };
    TranslationResult r;
    r.mapped1 = carry(grasp.point1());
    r.mapped2 = carry(grasp.point2());
    const auto near1 = grasp::nearest_contour_point(object, r.mapped1);
    const auto near2 = grasp::nearest_contour_point(object, r.mapped2);
    if (near1 && near2) r.grasp = grasp::GraspDescription::from_location(object, grasp.gripper(), *near1, *near2);
    r.status = r.grasp ? TranslationStatus::ok : TranslationStatus::off_contour;
    return r;
  }

 private:
  double turn_rad_;
};

cv::Mat disk_mask() {
  cv::Mat mask(400, 400, CV_8U, cv::Scalar(0));
  cv::circle(mask, {200, 200}, 150, cv::Scalar(255), cv::FILLED, cv::LINE_AA);
  return mask;
}

// An L of bars a few pixels thick in the image, like the Allen wrench.
cv::Mat thin_l_mask() {
  cv::Mat mask(400, 400, CV_8U, cv::Scalar(0));
  cv::rectangle(mask, cv::Rect(40, 300, 320, 24), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(40, 120, 24, 200), cv::Scalar(255), cv::FILLED);
  return mask;
}

}  // namespace

TEST_CASE("stereo: on a thin part the disparity-carried points stay on the reference point's own edge", "[stereo]") {
  const StereoScene s = scene(thin_l_mask(), {0.0, 0.0, 0.0});
  // Across the upright bar, a third of the way down: its two edges a few pixels apart.
  const cv::Rect box = s.left.bounding_box;
  std::vector<ContourCrossing> crossings;
  line_crossings(s.left, cv::Point2d(0.0, box.y + 0.3 * box.height), cv::Point2d(1.0, 0.0), crossings);
  REQUIRE(crossings.size() == 2);
  const auto across = grasp::GraspDescription::from_location(s.left, search_params().evaluation.gripper, crossings[0].location,
                                                             crossings[1].location);
  REQUIRE(across);
  const grasp::GraspDescription& left_grasp = *across;
  REQUIRE(cv::norm(left_grasp.point2() - left_grasp.point1()) < 10.0);
  const cv::Matx33d right_from_left = s.right_from_silhouette * s.left_from_silhouette.inv();
  const std::pair truth{apply(right_from_left, left_grasp.point1()), apply(right_from_left, left_grasp.point2())};
  INFO("grasp opening " << cv::norm(left_grasp.point2() - left_grasp.point1()) << " px");
  StereoOptions disparity;
  disparity.disparity_max_shift_px = 15.0;
  // A carried grasp 10 degrees off lands anywhere along the bars; the disparity-carried points do not.
  TurningTranslator turning(10.0);
  const StereoGrasp fixed =
      translate_stereo(turning, s.head, vision::CameraSide::left, left_grasp, s.right, vision::CameraSide::left, disparity);
  REQUIRE(fixed.other.ok());
  CHECK(point_error({fixed.other.grasp->point1(), fixed.other.grasp->point2()}, truth) < 2.5);
  REQUIRE(fixed.point1.ok());
  REQUIRE(fixed.point2.ok());
  CHECK(std::abs(fixed.point1.point_m.z() - depth_m) < 0.015);
  CHECK(std::abs(fixed.point2.point_m.z() - depth_m) < 0.015);
}

TEST_CASE("stereo: the centroids' disparity puts back a grasp a translation turned on a disk, or replaces a failed one",
          "[stereo]") {
  const StereoScene s = scene(disk_mask(), {0.0, 0.01, 0.0});
  const grasp::GraspDescription left_grasp = best_grasp(s.left);
  const cv::Matx33d right_from_left = s.right_from_silhouette * s.left_from_silhouette.inv();
  const std::pair truth{apply(right_from_left, left_grasp.point1()), apply(right_from_left, left_grasp.point2())};
  StereoOptions disparity;
  disparity.disparity_max_shift_px = 15.0;

  TurningTranslator turning(20.0);
  const StereoGrasp plain = translate_stereo(turning, s.head, vision::CameraSide::left, left_grasp, s.right);
  REQUIRE(plain.other.ok());
  CHECK(point_error({plain.other.grasp->point1(), plain.other.grasp->point2()}, truth) > 10.0);
  const StereoGrasp fixed =
      translate_stereo(turning, s.head, vision::CameraSide::left, left_grasp, s.right, vision::CameraSide::left, disparity);
  REQUIRE(fixed.other.ok());
  CHECK(point_error({fixed.other.grasp->point1(), fixed.other.grasp->point2()}, truth) < 2.5);
  CHECK_THAT(fixed.other.note, Catch::Contains("centroids' disparity") && Catch::Contains("turning"));
  REQUIRE(fixed.point1.ok());
  CHECK(std::abs(fixed.point1.point_m.z() - depth_m) < 0.015);

  // A translation in agreement with the carried points is kept as it is.
  TurningTranslator straight(0.0);
  const StereoGrasp kept =
      translate_stereo(straight, s.head, vision::CameraSide::left, left_grasp, s.right, vision::CameraSide::left, disparity);
  REQUIRE(kept.other.ok());
  CHECK(kept.other.note.empty());

  // The moments cannot orient a disk: the translation fails, and the carried points replace it.
  MomentsTranslator moments;
  const StereoGrasp failed = translate_stereo(moments, s.head, vision::CameraSide::left, left_grasp, s.right);
  CHECK(failed.other.status == TranslationStatus::axes_undefined);
  const StereoGrasp replaced =
      translate_stereo(moments, s.head, vision::CameraSide::left, left_grasp, s.right, vision::CameraSide::left, disparity);
  REQUIRE(replaced.other.ok());
  CHECK(point_error({replaced.other.grasp->point1(), replaced.other.grasp->point2()}, truth) < 2.5);
  CHECK_THAT(replaced.other.note, Catch::Contains("axes_undefined"));
}

}  // namespace agarre::tracking::test
