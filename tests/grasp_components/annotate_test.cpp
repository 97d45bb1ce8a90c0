// grasp.annotate (thesis figures 5.7, 5.10): the grasp layer changes the pixels where the
// grasp is, regions and candidates are drawn, and there is no output without an image.
#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "agarre/grasp/port_types.hpp"
#include "grasp_fixture.hpp"
#include "test_support.hpp"

namespace {
using namespace agarre;
using namespace agarre::grasp;
using agarre::test::output_value;
using agarre::grasp::test::GraspPipeline;

const cv::Rect kPlate(100, 150, 200, 80);

cv::Mat plate_image() {
  cv::Mat grey(400, 400, CV_8UC1, cv::Scalar(0));
  cv::rectangle(grey, kPlate, cv::Scalar(255), cv::FILLED);
  return grey;
}

const Image* annotated(GraspPipeline& p) { return output_value<Image>(p.task(), "annotate", "image"); }

// Pixels of `area` that differ between two BGR images.
int changed_in(const cv::Mat& a, const cv::Mat& b, cv::Rect area) {
  area &= cv::Rect(0, 0, a.cols, a.rows);
  cv::Mat diff;
  cv::absdiff(a(area), b(area), diff);
  cv::Mat grey;
  cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
  return cv::countNonZero(grey);
}
// In the 5x5 square around `p`.
int changed_around(const cv::Mat& a, const cv::Mat& b, cv::Point2d p) {
  return changed_in(a, b, cv::Rect(cvRound(p.x) - 2, cvRound(p.y) - 2, 5, 5));
}

}  // namespace

TEST_CASE("the grasp layer is drawn at the selected grasp's contacts", "[annotate]") {
  const cv::Mat image = plate_image();
  const vision::ObjectDescription plate = grasp::test::describe(image);
  GraspPipeline with_grasp(grasp::test::Settings{{"annotate.caption", "false"}, {"annotate.legend", "false"}});
  with_grasp.cycle(plate, image);
  const SelectedGrasp* grasp = output_value<SelectedGrasp>(with_grasp.task(), "search", "grasp");
  REQUIRE(grasp);
  const Image* drawn = annotated(with_grasp);
  REQUIRE(drawn);
  CHECK(drawn->pixels.type() == CV_8UC3);
  CHECK(drawn->pixels.size() == image.size());
  CHECK(drawn->camera == "left");

  cv::Mat plain;
  cv::cvtColor(image, plain, cv::COLOR_GRAY2BGR);
  for (cv::Point2d contact : {grasp->point1, grasp->point2}) {
    INFO("contact at " << contact.x << ", " << contact.y);
    CHECK(changed_around(drawn->pixels, plain, contact) > 10);
    // The contact dot is white with a red rim: the selected grasp's colours are there.
    const cv::Vec3b centre = drawn->pixels.at<cv::Vec3b>(cvRound(contact.y), cvRound(contact.x));
    CHECK(centre == cv::Vec3b(255, 255, 255));
  }
  // Far from the object nothing is drawn (no caption, no legend).
  CHECK(changed_in(drawn->pixels, plain, {0, 0, 120, 60}) == 0);
  CHECK(changed_in(drawn->pixels, plain, {0, 330, 120, 70}) == 0);
  // The middle of the arrow is red (BGR 0, 0, 255) or nearly so, antialiased.
  const cv::Point2d middle = (grasp->point1 + grasp->point2) * 0.5;
  const cv::Vec3b mid = drawn->pixels.at<cv::Vec3b>(cvRound(middle.y), cvRound(middle.x));
  CHECK(mid[2] > 200);
  CHECK(mid[1] < 60);
}

TEST_CASE("grasp regions and the legend and caption change the image where they are", "[annotate]") {
  const cv::Mat image = plate_image();
  const vision::ObjectDescription plate = grasp::test::describe(image);
  GraspPipeline p;
  p.cycle(plate, image);
  const GraspCandidates* candidates = output_value<GraspCandidates>(p.task(), "search", "candidates");
  REQUIRE(candidates);
  REQUIRE_FALSE(candidates->regions.empty());
  const Image* drawn = annotated(p);
  REQUIRE(drawn);
  cv::Mat plain;
  cv::cvtColor(image, plain, cv::COLOR_GRAY2BGR);
  const RegionTrace& region = candidates->regions.front();
  CHECK(changed_around(drawn->pixels, plain, region.points[region.points.size() / 2]) > 0);
  CHECK(changed_in(drawn->pixels, plain, {0, 0, 120, 20}) > 50);     // the caption, top left
  CHECK(changed_in(drawn->pixels, plain, {0, 330, 120, 70}) > 50);  // the legend, bottom left
}

TEST_CASE("no image gives no annotated image, and no object gives the plain image", "[annotate]") {
  GraspPipeline p(grasp::test::Settings{{"annotate.caption", "false"}, {"annotate.legend", "false"}});
  p.cycle(grasp::test::rectangle_object(kPlate));
  CHECK_FALSE(annotated(p));
  const cv::Mat image = plate_image();
  p.cycle(std::nullopt, image);
  const Image* drawn = annotated(p);
  REQUIRE(drawn);
  cv::Mat plain;
  cv::cvtColor(image, plain, cv::COLOR_GRAY2BGR);
  cv::Mat diff;
  cv::absdiff(drawn->pixels, plain, diff);
  CHECK(cv::countNonZero(diff.reshape(1)) == 0);
}
