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

// The projections of a 3D polygon (left camera frame) filled into a 640x480 grey image: a pixel
// is the template's when its centre is inside the projected polygon (pixel.hpp's convention;
// cv::fillPoly also fills the pixels an edge only touches, which would bias the test by half a pixel).
cv::Mat render(const std::vector<Eigen::Vector3d>& polygon_left_m, vision::CameraSide side) {
  const vision::StereoHead& head = testing::sim_head();
  cv::Mat image(head.camera(side).height_px, head.camera(side).width_px, CV_8UC1, cv::Scalar(210));
  std::vector<cv::Point2f> vertices;
  for (const Eigen::Vector3d& p : polygon_left_m) {
    const vision::Projection q = vision::project(head.camera(side), head.transfer(p, vision::CameraSide::left, side));
    vertices.emplace_back(static_cast<float>(q.pixel.u_px), static_cast<float>(q.pixel.v_px));
  }
  const cv::Rect box = cv::boundingRect(vertices) & cv::Rect(0, 0, image.cols, image.rows);
  for (int v = box.y; v < box.y + box.height; ++v)
    for (int u = box.x; u < box.x + box.width; ++u)
      if (cv::pointPolygonTest(vertices, cv::Point2f(static_cast<float>(u), static_cast<float>(v)), false) > 0)
        image.at<std::uint8_t>(v, u) = 40;
  return image;
}

// A 4 cm x 3 cm template 20 cm away, its bottom side from (x0, 0.06) turned by `angle_deg`.
std::vector<Eigen::Vector3d> template_corners_3d(double angle_deg) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const Eigen::Vector3d bottom_left{0.01, 0.06, 0.2};
  const Eigen::Vector3d along{std::cos(a), std::sin(a), 0.0};
  const Eigen::Vector3d up{std::sin(a), -std::cos(a), 0.0};
  return {bottom_left, bottom_left + 0.04 * along, bottom_left + 0.04 * along + 0.03 * up, bottom_left + 0.03 * up};
}

double distance(const vision::Pixel& a, const vision::Pixel& b) { return std::hypot(a.u_px - b.u_px, a.v_px - b.v_px); }

}  // namespace

TEST_CASE("the landmark is the template's side closest to the finger border, within the pixel quantization") {
  const double angle = GENERATE(0.0, 8.0, -12.0);
  const std::vector<Eigen::Vector3d> corners = template_corners_3d(angle);
  const cv::Mat left = render(corners, vision::CameraSide::left);
  const cv::Mat right = render(corners, vision::CameraSide::right);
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
  const std::vector<Eigen::Vector3d> corners = template_corners_3d(5.0);
  const cv::Mat left = render(corners, vision::CameraSide::left);
  const cv::Mat right = render(corners, vision::CameraSide::right);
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
  const std::vector<Eigen::Vector3d> corners = template_corners_3d(0.0);
  const cv::Mat good = render(corners, vision::CameraSide::left);
  const cv::Mat good_right = render(corners, vision::CameraSide::right);

  const cv::Mat blank(480, 640, CV_8UC1, cv::Scalar(128));
  CHECK_THAT(learn_landmark(good, blank, head, ImageBorder::bottom).error,
             Contains("cannot binarize the template in the right image"));

  const cv::Mat small(240, 320, CV_8UC1, cv::Scalar(0));
  CHECK_THAT(learn_landmark(small, good_right, head, ImageBorder::bottom).error,
             Contains("the left image is 320x240, the calibration's camera 640x480"));

  const std::vector<Eigen::Vector3d> triangle{{0.0, 0.06, 0.2}, {0.05, 0.06, 0.2}, {0.02, 0.02, 0.2}};
  CHECK_THAT(learn_landmark(render(triangle, vision::CameraSide::left), render(triangle, vision::CameraSide::right),
                            head, ImageBorder::bottom)
                 .error,
             Contains("found 3 corners"));

  const std::vector<Eigen::Vector3d> cut{{0.01, 0.06, 0.2}, {0.05, 0.06, 0.2}, {0.05, -0.2, 0.2}, {0.01, -0.2, 0.2}};
  CHECK_THAT(learn_landmark(render(cut, vision::CameraSide::left), render(cut, vision::CameraSide::right), head,
                            ImageBorder::bottom)
                 .error,
             Contains("touches the border in the left image"));

  // Swapped images: every disparity is negative.
  CHECK_THAT(learn_landmark(good_right, good, head, ImageBorder::bottom).error, Contains("negative disparity"));
}
