// The off-line landmark procedure (thesis §6.4.5, algorithm 6.1) on template images rendered
// with the camera model: a dark rectangle on a light background, projected into both images.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "agarre/control/landmark_procedure.hpp"
#include "agarre/vision/projection.hpp"
#include "target_scene.hpp"

using namespace agarre;
using namespace agarre::control;
using Catch::Matchers::Contains;

namespace {

double distance(const vision::Pixel& a, const vision::Pixel& b) { return std::hypot(a.u_px - b.u_px, a.v_px - b.v_px); }

}  // namespace

TEST_CASE("the landmark is the template's side closest to the finger border, within the pixel quantization") {
  const double angle = GENERATE(0.0, 8.0, -12.0);
  const std::vector<Eigen::Vector3d> corners = testing::template_corners(angle);
  const cv::Mat left = testing::render_template(corners, vision::CameraSide::left);
  const cv::Mat right = testing::render_template(corners, vision::CameraSide::right);
  const LandmarkProcedureResult r = learn_landmark(left, right, testing::sim_head(), ImageBorder::bottom);
  INFO("angle " << angle << ": " << r.error);
  REQUIRE(r.landmark);
  const LandmarkImage expected = testing::landmark_image(corners[0], corners[1]);
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    INFO("extremum " << i + 1 << ": found (" << r.landmark->left[k].u_px << ", " << r.landmark->left[k].v_px
                     << "), expected (" << expected.left[k].u_px << ", " << expected.left[k].v_px << ")");
    CHECK(distance(r.landmark->left[k], expected.left[k]) < 0.75);
    CHECK(distance(r.landmark->right[k], expected.right[k]) < 0.75);
  }
  REQUIRE(r.segment);
  // A pixel is 0.3 mm at 20 cm; an axis-aligned edge is only known to a pixel.
  CHECK(r.segment->length_m == Approx(0.04).margin(0.0004));
  CHECK(r.segment->depth_m() == Approx(0.2).margin(0.002));
  CHECK(r.segment->normal.y() < -0.9);  // the free space is above the landmark
}

TEST_CASE("another border selects another side of the same template") {
  const std::vector<Eigen::Vector3d> corners = testing::template_corners(5.0);
  const cv::Mat left = testing::render_template(corners, vision::CameraSide::left);
  const cv::Mat right = testing::render_template(corners, vision::CameraSide::right);
  const LandmarkProcedureResult r = learn_landmark(left, right, testing::sim_head(), ImageBorder::top);
  REQUIRE(r.landmark);
  // The top side runs from corner 3 (left) to corner 2 (right) of the template.
  const LandmarkImage expected = testing::landmark_image(corners[3], corners[2], ImageBorder::top);
  CHECK(distance(r.landmark->left[0], expected.left[0]) < 0.75);
  CHECK(distance(r.landmark->left[1], expected.left[1]) < 0.75);
  CHECK(r.landmark->finger_border == ImageBorder::top);
  CHECK(r.segment->normal.y() > 0.9);
}

TEST_CASE("unusable template images are refused with a reason naming the image") {
  const vision::StereoHead& head = testing::sim_head();
  const std::vector<Eigen::Vector3d> corners = testing::template_corners(0.0);
  const cv::Mat good = testing::render_template(corners, vision::CameraSide::left);
  const cv::Mat good_right = testing::render_template(corners, vision::CameraSide::right);

  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
  CHECK_THAT(learn_landmark(good, blank, head, ImageBorder::bottom).error,
             Contains("cannot binarize the template in the right image"));

  const cv::Mat small(240, 320, CV_8UC1, cv::Scalar(0));
  CHECK_THAT(learn_landmark(small, good_right, head, ImageBorder::bottom).error,
             Contains("the left image is 320x240, the calibration's camera 640x480"));

  const std::vector<Eigen::Vector3d> triangle{{0.0, 0.06, 0.2}, {0.05, 0.06, 0.2}, {0.02, 0.02, 0.2}};
  CHECK_THAT(learn_landmark(testing::render_template(triangle, vision::CameraSide::left), testing::render_template(triangle, vision::CameraSide::right),
                            head, ImageBorder::bottom)
                 .error,
             Contains("found 3 corners"));

  const std::vector<Eigen::Vector3d> cut{{0.01, 0.06, 0.2}, {0.05, 0.06, 0.2}, {0.05, -0.2, 0.2}, {0.01, -0.2, 0.2}};
  CHECK_THAT(learn_landmark(testing::render_template(cut, vision::CameraSide::left), testing::render_template(cut, vision::CameraSide::right), head,
                            ImageBorder::bottom)
                 .error,
             Contains("touches the border in the left image"));

  // Swapped images: every disparity is negative.
  CHECK_THAT(learn_landmark(good_right, good, head, ImageBorder::bottom).error, Contains("negative disparity"));
}
