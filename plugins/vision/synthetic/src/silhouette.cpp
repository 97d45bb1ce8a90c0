#include "agarre/vision/silhouette.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/read_image.hpp"

namespace agarre::vision {
namespace {

// Empty pixels kept around the object so that bilinear sampling at its edge fades to zero.
constexpr int kMarginPx = 2;
// Built-in shapes are drawn this many times finer, then averaged down: anti-aliased edges.
constexpr int kSupersampling = 4;

cv::Point2d coverage_centroid(const cv::Mat& coverage) {
  const cv::Moments m = cv::moments(coverage, /*binaryImage=*/false);
  return {m.m10 / m.m00, m.m01 / m.m00};
}

}  // namespace

double Silhouette::area_m2() const { return cv::sum(coverage)[0] / 255.0 * pixel_size_m * pixel_size_m; }

std::optional<BuiltinShape> builtin_shape_from_name(const std::string& name) {
  if (name == "ring") return BuiltinShape::ring;
  if (name == "rectangle_with_hole") return BuiltinShape::rectangle_with_hole;
  if (name == "disk") return BuiltinShape::disk;
  return std::nullopt;
}

Silhouette make_builtin_silhouette(BuiltinShape shape, double size_m, double pixel_size_m) {
  const double fine_px = pixel_size_m / kSupersampling;
  const int side = std::max(8, static_cast<int>(std::ceil(size_m / fine_px)));
  cv::Mat fine;
  switch (shape) {
    case BuiltinShape::disk:
    case BuiltinShape::ring: {
      fine = cv::Mat::zeros(side, side, CV_8UC1);
      const cv::Point centre(side / 2, side / 2);
      cv::circle(fine, centre, side / 2, cv::Scalar(255), cv::FILLED);
      if (shape == BuiltinShape::ring) cv::circle(fine, centre, side / 4, cv::Scalar(0), cv::FILLED);
      break;
    }
    case BuiltinShape::rectangle_with_hole: {
      const int height = static_cast<int>(std::lround(0.6 * side));
      fine = cv::Mat(height, side, CV_8UC1, cv::Scalar(255));
      const cv::Size hole(static_cast<int>(0.3 * side), static_cast<int>(0.2 * side));
      const cv::Point hole_centre(static_cast<int>(0.65 * side), height / 2);
      fine(cv::Rect(hole_centre - cv::Point(hole.width / 2, hole.height / 2), hole)) = cv::Scalar(0);
      break;
    }
  }
  return *silhouette_from_mask(fine, size_m, pixel_size_m);
}

std::optional<Silhouette> silhouette_from_mask(const cv::Mat& mask, double size_m, double pixel_size_m) {
  cv::Mat object = mask;
  if (object.channels() != 1) cv::cvtColor(mask, object, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point> points;
  cv::findNonZero(object, points);
  if (points.empty()) return std::nullopt;
  const cv::Rect box = cv::boundingRect(points);
  cv::Mat binary;
  cv::compare(object(box), 0, binary, cv::CMP_GT);  // 255 where the object is

  // Scale so that the largest side of the bounding box spans size_m.
  const double target_px = size_m / pixel_size_m;
  const double scale = target_px / std::max(box.width, box.height);
  const cv::Size scaled(std::max(1, static_cast<int>(std::lround(box.width * scale))),
                        std::max(1, static_cast<int>(std::lround(box.height * scale))));
  cv::Mat resampled;
  cv::resize(binary, resampled, scaled, 0, 0, scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);

  Silhouette s;
  cv::copyMakeBorder(resampled, s.coverage, kMarginPx, kMarginPx, kMarginPx, kMarginPx, cv::BORDER_CONSTANT,
                     cv::Scalar(0));
  // The resampled box is box.width * scale wide up to rounding: the pixel size absorbs it, so
  // that the largest side is exactly size_m.
  s.pixel_size_m = size_m / std::max(scaled.width, scaled.height);
  s.centroid_px = coverage_centroid(s.coverage);
  return s;
}

SilhouetteLoad load_silhouette(const std::filesystem::path& file, double size_m, double pixel_size_m) {
  SilhouetteLoad out;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    out.error = "silhouette file '" + file.string() + "' does not exist";
    return out;
  }
  const auto read = read_image(file, cv::IMREAD_GRAYSCALE);
  if (!read.error.empty()) {
    out.error = "silhouette file " + read.error;
    return out;
  }
  const cv::Mat& mask = read.pixels;
  out.silhouette = silhouette_from_mask(mask, size_m, pixel_size_m);
  if (!out.silhouette) out.error = "silhouette file '" + file.string() + "' has no object pixel (all zero)";
  return out;
}

}  // namespace agarre::vision
