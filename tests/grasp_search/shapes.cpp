#include "shapes.hpp"

#include <cmath>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/object_extractor.hpp"

namespace agarre::grasp::test {

cv::Mat blank(int width, int height) { return cv::Mat::zeros(height, width, CV_8UC1); }

vision::ObjectDescription describe(const cv::Mat& binary) {
  vision::ObjectExtractor extractor;
  vision::ObjectList objects;
  const auto extracted = extractor.extract(binary, objects);
  REQUIRE(extracted.ok);
  REQUIRE(!objects.objects.empty());
  std::size_t largest = 0;
  for (std::size_t i = 1; i < objects.objects.size(); ++i)
    if (objects.objects[i].moments.area_px2 > objects.objects[largest].moments.area_px2) largest = i;
  return objects.objects[largest];
}

vision::ObjectDescription rectangle(cv::Rect rect) {
  cv::Mat image = blank();
  cv::rectangle(image, rect, 255, cv::FILLED);
  return describe(image);
}

vision::ObjectDescription disk(cv::Point centre, int radius) {
  cv::Mat image = blank();
  cv::circle(image, centre, radius, 255, cv::FILLED, cv::LINE_8);
  return describe(image);
}

vision::ObjectDescription ring(cv::Point centre, int outer_radius, int inner_radius) {
  cv::Mat image = blank();
  cv::circle(image, centre, outer_radius, 255, cv::FILLED, cv::LINE_8);
  cv::circle(image, centre, inner_radius, 0, cv::FILLED, cv::LINE_8);
  return describe(image);
}

vision::ObjectDescription polygon(const std::vector<cv::Point>& vertices) {
  cv::Mat image = blank();
  cv::fillPoly(image, std::vector<std::vector<cv::Point>>{vertices}, 255, cv::LINE_8);
  return describe(image);
}

SearchParams params_for(double max_opening_px, double finger_width_px, double min_opening_px) {
  SearchParams params;
  params.evaluation.gripper = {finger_width_px, min_opening_px, max_opening_px};
  return params;
}

namespace {

bool inside_silhouette(const vision::ObjectDescription& object, cv::Point2d p) {
  const auto inside = [&](const vision::Contour& contour) {
    std::vector<cv::Point2f> polygon(contour.points.begin(), contour.points.end());
    return cv::pointPolygonTest(polygon, cv::Point2f(p), false) > 0;
  };
  if (!inside(object.external())) return false;
  for (const auto& hole : object.holes())
    if (inside(hole)) return false;
  return true;
}

cv::Point2d independent_inward_normal(const vision::ObjectDescription& object, vision::LocationCoord at, int k) {
  const auto& points = object.contours[at.contour].points;
  const int n = static_cast<int>(points.size());
  const cv::Point2d chord = points[(at.point + k) % n] - points[(at.point - k + n) % n];
  cv::Point2d normal = cv::Point2d(-chord.y, chord.x) / std::hypot(chord.x, chord.y);
  if (!inside_silhouette(object, points[at.point] + 1.5 * normal)) normal = -normal;
  return normal;
}

}  // namespace

bool force_closure(const vision::ObjectDescription& object, vision::LocationCoord first,
                   vision::LocationCoord second, double mu, int k) {
  const cv::Point2d p1 = object.contours[first.contour].points[first.point];
  const cv::Point2d p2 = object.contours[second.contour].points[second.point];
  const cv::Point2d line = p2 - p1;
  const cv::Point2d u = line / std::hypot(line.x, line.y);
  const cv::Point2d n1 = independent_inward_normal(object, first, k);
  const cv::Point2d n2 = independent_inward_normal(object, second, k);
  const cv::Point2d push1 = n1.dot(u) >= 0 ? u : -u;  // along the line, into the object
  const cv::Point2d push2 = n2.dot(u) >= 0 ? u : -u;
  const double cos_cone = std::cos(std::atan(mu));
  return push1.dot(push2) < 0.0 && n1.dot(push1) >= cos_cone && n2.dot(push2) >= cos_cone;
}

}  // namespace agarre::grasp::test
