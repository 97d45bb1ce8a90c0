#include "agarre/control/landmark_procedure.hpp"

#include <algorithm>
#include <limits>

#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/otsu_binarizer.hpp"

namespace agarre::control {

namespace {

struct ImageSide {
  std::array<cv::Point2d, 4> corners{};
  std::array<vision::Pixel, 2> extrema{};
  std::string error;
};

// Algorithm 6.1's body for one image.
ImageSide landmark_in_image(const cv::Mat& image, const vision::CameraIntrinsics& camera, ImageBorder border,
                            const LandmarkProcedureParams& params, const char* name) {
  ImageSide out;
  const std::string in_image = std::string(" in the ") + name + " image";
  if (image.cols != camera.width_px || image.rows != camera.height_px) {
    out.error = "the " + std::string(name) + " image is " + std::to_string(image.cols) + "x" +
                std::to_string(image.rows) + ", the calibration's camera " + std::to_string(camera.width_px) + "x" +
                std::to_string(camera.height_px);
    return out;
  }
  vision::OtsuBinarizer binarizer;
  cv::Mat binary;
  if (const auto b = binarizer.binarize(image, binary); !b.ok) {
    out.error = "cannot binarize the template" + in_image + ": " + b.reason;
    return out;
  }
  vision::ObjectExtractor extractor;
  vision::ObjectList objects;
  if (const auto e = extractor.extract(binary, objects); !e.ok) {
    out.error = "no template" + in_image + ": " + e.reason;
    return out;
  }
  const auto largest = std::max_element(objects.objects.begin(), objects.objects.end(), [](const auto& a, const auto& b) {
    return a.moments.area_px2 < b.moments.area_px2;
  });
  if (largest->touches_border) {
    out.error = "the template touches the border" + in_image + ": it must be seen whole";
    return out;
  }
  const CornerDetection corners = template_corners(largest->external(), params.corners);
  if (!corners.corners) {
    out.error = "the template" + in_image + ": " + corners.error;
    return out;
  }
  out.corners = corners.corners->corners;
  // The side whose midpoint is closest to the border (§6.4.5).
  int best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int j = 0; j < 4; ++j) {
    const cv::Point2d mid = 0.5 * (out.corners[static_cast<std::size_t>(j)] + out.corners[static_cast<std::size_t>((j + 1) % 4)]);
    const double d = distance_to_border(camera, {mid.x, mid.y}, border);
    if (d < best_distance) {
      best_distance = d;
      best = j;
    }
  }
  cv::Point2d a = out.corners[static_cast<std::size_t>(best)];
  cv::Point2d b = out.corners[static_cast<std::size_t>((best + 1) % 4)];
  // Extremum 1 first along the border, so that the two images agree.
  const bool horizontal_border = border == ImageBorder::top || border == ImageBorder::bottom;
  if (horizontal_border ? b.x < a.x : b.y < a.y) std::swap(a, b);
  out.extrema = {vision::Pixel{a.x, a.y}, vision::Pixel{b.x, b.y}};
  return out;
}

}  // namespace

LandmarkProcedureResult learn_landmark(const cv::Mat& left, const cv::Mat& right, const vision::StereoHead& head,
                                       ImageBorder finger_border, const LandmarkProcedureParams& params) {
  LandmarkProcedureResult out;
  if (const auto problems = head.problems(); !problems.empty()) {
    out.error = "unusable stereo head: " + problems.front();
    return out;
  }
  const ImageSide l = landmark_in_image(left, head.left, finger_border, params, "left");
  if (!l.error.empty()) {
    out.error = l.error;
    return out;
  }
  const ImageSide r = landmark_in_image(right, head.right, finger_border, params, "right");
  if (!r.error.empty()) {
    out.error = r.error;
    return out;
  }
  out.corners = {l.corners, r.corners};
  const LandmarkImage landmark{l.extrema, r.extrema, finger_border};
  const LandmarkRecovery recovered = recover_landmark(head, landmark, vision::CameraSide::left);
  if (!recovered.segment) {
    out.error = "the landmark found in the images is unusable: " + recovered.error;
    return out;
  }
  out.landmark = landmark;
  out.segment = recovered.segment;
  return out;
}

}  // namespace agarre::control
