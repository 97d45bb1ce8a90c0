#include "scenes.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/projection.hpp"
#include "agarre/vision/rigid_transform.hpp"
#include "agarre/vision/simulated_stereo_head.hpp"

namespace agarre::tracking::test {

namespace {
const cv::Size image_size(640, 480);
const cv::Point2d centre(319.5, 239.5);
}  // namespace

cv::Mat plate_mask() {
  const std::vector<cv::Point> outline{{240, 190}, {380, 190}, {400, 210}, {400, 290}, {330, 290},
                                       {330, 265}, {310, 265}, {310, 290}, {240, 290}};
  cv::Mat mask = cv::Mat::zeros(image_size, CV_8UC1);
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{outline}, 255);
  return mask;
}

cv::Mat mpeg7_mask(const std::string& name) {
  const cv::Mat raw = cv::imread((std::filesystem::path(AGARRE_MPEG7_DIR) / (name + ".png")).string(), cv::IMREAD_GRAYSCALE);
  if (raw.empty()) return {};
  const cv::Rect box = cv::boundingRect(raw > 0);
  const double scale = 200.0 / std::max(box.width, box.height);
  cv::Mat resized;
  cv::resize(raw(box), resized, cv::Size(), scale, scale, cv::INTER_AREA);
  cv::Mat mask = cv::Mat::zeros(image_size, CV_8UC1);
  const cv::Rect target((image_size.width - resized.cols) / 2, (image_size.height - resized.rows) / 2, resized.cols,
                        resized.rows);
  resized.copyTo(mask(target));
  return mask > 127;
}

cv::Matx33d similarity(double angle_deg, double scale, cv::Point2d shift) {
  const double a = angle_deg * CV_PI / 180.0;
  const double c = scale * std::cos(a), s = scale * std::sin(a);
  // p' = centre + shift + S R (p - centre)
  return {c, -s, centre.x + shift.x - c * centre.x + s * centre.y,
          s, c,  centre.y + shift.y - s * centre.x - c * centre.y,
          0, 0,  1};
}

cv::Matx33d plane_view(double tilt_x_deg, double tilt_y_deg, double distance_m) {
  const vision::StereoHead head = vision::simulated_stereo_head();
  const vision::RigidTransform pose = vision::RigidTransform::from_rpy(
      {0.0, 0.0, distance_m}, {0.0, tilt_y_deg * CV_PI / 180.0, tilt_x_deg * CV_PI / 180.0});
  std::vector<cv::Point2f> from, to;
  for (const cv::Point2d corner : {cv::Point2d(0, 0), cv::Point2d(639, 0), cv::Point2d(639, 479), cv::Point2d(0, 479)}) {
    const Eigen::Vector3d on_plane((corner.x - centre.x) * 1e-3, (corner.y - centre.y) * 1e-3, 0.0);
    const vision::Projection p = vision::project(head.left, pose * on_plane);
    REQUIRE(p.has_pixel());
    from.emplace_back(corner);
    to.emplace_back(static_cast<float>(p.pixel.u_px), static_cast<float>(p.pixel.v_px));
  }
  return cv::Matx33d(cv::getPerspectiveTransform(from, to));
}

vision::ObjectDescription describe(const cv::Mat& binary) {
  vision::ObjectExtractor extractor;
  vision::ObjectList objects;
  REQUIRE(extractor.extract(binary, objects).ok);
  REQUIRE(!objects.objects.empty());
  return *std::max_element(objects.objects.begin(), objects.objects.end(), [](const auto& a, const auto& b) {
    return a.moments.area_px2 < b.moments.area_px2;
  });
}

vision::ObjectDescription view(const cv::Mat& mask, const cv::Matx33d& h, double noise_sigma, int rng_seed) {
  cv::Mat grey;
  cv::warpPerspective(mask, grey, cv::Mat(h), image_size, cv::INTER_LINEAR);
  if (noise_sigma > 0.0) {
    cv::Mat noisy;
    grey.convertTo(noisy, CV_32F);
    cv::GaussianBlur(noisy, noisy, cv::Size(5, 5), 1.0);  // a lens's edge ramp, so noise moves the edge
    cv::Mat noise(noisy.size(), CV_32F);
    cv::RNG rng(static_cast<std::uint64_t>(rng_seed));
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
    noisy += noise;
    noisy.convertTo(grey, CV_8U);
  }
  return describe(grey > 127);
}

cv::Point2d apply(const cv::Matx33d& h, cv::Point2d p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

grasp::SearchParams search_params() {
  grasp::SearchParams params;
  params.evaluation.gripper.max_opening_px = 400.0;
  return params;
}

grasp::GraspDescription best_grasp(const vision::ObjectDescription& object) {
  grasp::GraspSearcher searcher(search_params());
  grasp::SearchResult result;
  REQUIRE(searcher.search(object, result) == grasp::SearchStatus::ok);
  return *result.best;
}

double point_error(std::pair<cv::Point2d, cv::Point2d> found, std::pair<cv::Point2d, cv::Point2d> truth) {
  return std::max(cv::norm(found.first - truth.first), cv::norm(found.second - truth.second));
}

}  // namespace agarre::tracking::test
