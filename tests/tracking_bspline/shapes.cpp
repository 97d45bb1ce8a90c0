#include "shapes.hpp"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/object_extractor.hpp"

namespace agarre::tracking::test {

ClosedBSpline lobed_spline(cv::Point2d centre, double radius, int lobes, double depth, int count) {
  std::vector<cv::Point2d> controls;
  for (int i = 0; i < count; ++i) {
    // Increasing angle is clockwise on the screen (v down).
    const double angle = 2.0 * std::numbers::pi * i / count;
    const double r = radius * (1.0 + depth * std::cos(lobes * angle));
    controls.push_back(centre + r * cv::Point2d(std::cos(angle), std::sin(angle)));
  }
  return ClosedBSpline(controls);
}

ClosedBSpline l_spline(cv::Point2d centre, double size) {
  // Corners doubled (two control points each) so that the quadratic spline keeps them tight.
  const std::vector<cv::Point2d> outline{{-1, -1}, {-0.2, -1}, {-0.2, 0.2}, {1, 0.2}, {1, 1}, {-1, 1}};
  std::vector<cv::Point2d> controls;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const cv::Point2d a = outline[i], b = outline[(i + 1) % outline.size()];
    controls.push_back(centre + size * (a + 0.15 * (b - a)));
    controls.push_back(centre + size * (a + 0.85 * (b - a)));
  }
  return ClosedBSpline(controls);
}

cv::Mat render(const ClosedBSpline& spline, cv::Size size, int object, int background, double noise_sigma,
               unsigned seed) {
  std::vector<cv::Point2d> samples;
  spline.sample(60 * spline.span_count(), samples);
  std::vector<cv::Point> polygon;
  for (const cv::Point2d& p : samples) polygon.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
  cv::Mat image(size, CV_8UC1, cv::Scalar(background));
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(object), cv::LINE_AA, 4);
  if (noise_sigma > 0.0) {
    cv::RNG rng(seed);
    cv::Mat noise(size, CV_32FC1);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
    cv::Mat noisy;
    image.convertTo(noisy, CV_32FC1);
    noisy += noise;
    noisy.convertTo(image, CV_8UC1);
  }
  return image;
}

vision::ObjectDescription describe(const cv::Mat& grey) {
  cv::Mat binary;
  cv::threshold(grey, binary, 127, 255, cv::THRESH_BINARY);
  vision::ObjectExtractor extractor;
  vision::ObjectList objects;
  const vision::ExtractionResult result = extractor.extract(binary, objects);
  REQUIRE(result.ok);
  std::size_t largest = 0;
  for (std::size_t i = 1; i < objects.objects.size(); ++i)
    if (objects.objects[i].moments.area_px2 > objects.objects[largest].moments.area_px2) largest = i;
  return objects.objects.at(largest);
}

vision::ObjectDescription mpeg7(const std::string& name) {
  std::string path = AGARRE_MPEG7_DIR "/";
  path += name;
  path += ".png";
  const cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  INFO(path);
  REQUIRE(!image.empty());
  return describe(image);
}

double max_control_distance(const ClosedBSpline& a, const ClosedBSpline& b) {
  REQUIRE(a.control_point_count() == b.control_point_count());
  double worst = 0.0;
  for (int i = 0; i < a.control_point_count(); ++i) {
    const cv::Point2d d = a.control_points()[i] - b.control_points()[i];
    worst = std::max(worst, std::hypot(d.x, d.y));
  }
  return worst;
}

double max_sample_distance(const ClosedBSpline& a, const ClosedBSpline& b, int samples) {
  double worst = 0.0;
  for (int i = 0; i < samples; ++i) {
    const double s = static_cast<double>(i) / samples;
    const cv::Point2d d = a.point_at(s) - b.point_at(s);
    worst = std::max(worst, std::hypot(d.x, d.y));
  }
  return worst;
}

}  // namespace agarre::tracking::test
