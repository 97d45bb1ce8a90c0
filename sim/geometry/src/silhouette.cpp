#include "agarre/sim/silhouette.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/sim/polygon_ops.hpp"
#include "agarre/vision/read_image.hpp"
#include "agarre/sim/polygon_validation.hpp"

namespace agarre::sim {

namespace {

cv::Mat object_mask(const cv::Mat& image) {
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  if (image.channels() == 4) cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  cv::Mat mask = grey != 0;
  // A border mostly "object" means a dark object on a light background.
  const int rows = mask.rows, cols = mask.cols;
  const double border = cv::countNonZero(mask.row(0)) + cv::countNonZero(mask.row(rows - 1)) +
                        cv::countNonZero(mask.col(0)) + cv::countNonZero(mask.col(cols - 1));
  if (border > (rows + cols)) mask = ~mask;
  // A frame of background, so that an object touching the edge still has a closed outline.
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  return padded;
}

// The contour (pixel centres, padded image) as a ring in pixels with y up, simplified.
Ring to_ring(const std::vector<cv::Point>& contour, double simplify_px) {
  std::vector<cv::Point> points = contour;
  if (simplify_px > 0.0) cv::approxPolyDP(contour, points, simplify_px, true);
  Ring ring;
  ring.reserve(points.size());
  for (const cv::Point& p : points) ring.emplace_back(p.x - 1.0, -(p.y - 1.0));
  return ring;
}

// Moves every vertex half a pixel away from the material (to the right of the edges, the ring
// being normalised): from the boundary pixels' centres to their outer edges.
Ring offset_half_pixel(const Ring& ring) {
  const std::size_t n = ring.size();
  Ring out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d1 = (ring[i] - ring[(i + n - 1) % n]).normalized();
    const Eigen::Vector2d d2 = (ring[(i + 1) % n] - ring[i]).normalized();
    const Eigen::Vector2d n1(d1.y(), -d1.x());
    const Eigen::Vector2d n2(d2.y(), -d2.x());
    // The miter point, limited at sharp turns where it would shoot off.
    out[i] = ring[i] + 0.5 * (n1 + n2) / std::max(1.0 + n1.dot(n2), 0.5);
  }
  return out;
}

struct Traced {
  PolygonWithHoles shape;  // pixels, y up
  int dropped_holes = 0;
};

Traced trace(const std::vector<std::vector<cv::Point>>& contours, const std::vector<cv::Vec4i>& hierarchy, int outer,
             const SilhouetteOptions& options, double simplify_px) {
  Traced traced;
  PolygonWithHoles raw;
  raw.outer = to_ring(contours[outer], simplify_px);
  for (int child = hierarchy[outer][2]; child >= 0; child = hierarchy[child][0]) {
    raw.holes.push_back(to_ring(contours[child], simplify_px));
  }
  normalise_orientation(raw);
  traced.shape.outer = remove_redundant_vertices(offset_half_pixel(raw.outer));
  for (const Ring& hole : raw.holes) {
    if (hole.size() < 3) {
      ++traced.dropped_holes;
      continue;
    }
    Ring offset = remove_redundant_vertices(offset_half_pixel(hole));
    if (offset.size() < 3 || std::abs(signed_area(offset)) < options.min_hole_area_px) {
      ++traced.dropped_holes;
      continue;
    }
    traced.shape.holes.push_back(std::move(offset));
  }
  normalise_orientation(traced.shape);
  return traced;
}

}  // namespace

SilhouetteShape silhouette_to_polygon(const cv::Mat& image, const SilhouetteOptions& options) {
  SilhouetteShape result;
  if (image.empty() || image.dims != 2) {
    result.errors.push_back("the image is empty");
    return result;
  }
  if ((options.metres_per_pixel > 0.0) == (options.longest_side_m > 0.0)) {
    result.errors.push_back("give exactly one scale: metres_per_pixel or longest_side_m, positive");
    return result;
  }
  if (!(options.simplify_px >= 0.0) || !(options.min_hole_area_px >= 0.0)) {
    result.errors.push_back("simplify_px and min_hole_area_px must be zero or positive");
    return result;
  }
  const cv::Mat mask = object_mask(image);
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
  int outer = -1;
  double best = -1.0;
  for (int i = 0; i < static_cast<int>(contours.size()); ++i) {
    if (hierarchy[i][3] >= 0) continue;  // a hole
    const double a = cv::contourArea(contours[i]) + static_cast<double>(contours[i].size());
    if (a > best) best = a, outer = i;
  }
  if (outer < 0) {
    result.errors.push_back("the image has no object pixel");
    return result;
  }
  cv::Mat labels;
  cv::connectedComponents(mask, labels, 8, CV_32S);
  const int label = labels.at<int>(contours[outer].front());
  result.pixel_area = cv::countNonZero(labels == label);

  const cv::Rect box = cv::boundingRect(contours[outer]);
  result.metres_per_pixel =
      options.metres_per_pixel > 0.0 ? options.metres_per_pixel : options.longest_side_m / std::max(box.width, box.height);

  // A coarse simplification can make a thin part cross itself: halve the tolerance until valid.
  std::vector<std::string> problems;
  for (double simplify = options.simplify_px;; simplify /= 2.0) {
    Traced traced = trace(contours, hierarchy, outer, options, simplify < 0.2 ? 0.0 : simplify);
    problems = validate(traced.shape, 1e-6);
    if (problems.empty()) {
      PolygonWithHoles shape = traced.shape;
      for (Eigen::Vector2d& p : shape.outer) p *= result.metres_per_pixel;
      for (Ring& hole : shape.holes) {
        for (Eigen::Vector2d& p : hole) p *= result.metres_per_pixel;
      }
      result.shape = std::move(shape);
      result.dropped_holes = traced.dropped_holes;
      return result;
    }
    if (simplify < 0.2) break;
  }
  for (const std::string& problem : problems) result.errors.push_back("the traced outline is not valid: " + problem);
  return result;
}

SilhouetteShape load_silhouette(const std::filesystem::path& image_file, const SilhouetteOptions& options) {
  const auto read = vision::read_image(image_file, cv::IMREAD_GRAYSCALE);
  if (!read.error.empty()) {
    SilhouetteShape result;
    result.errors.push_back(image_file.string() + ": cannot read the image: " + read.error);
    return result;
  }
  const cv::Mat& image = read.pixels;
  SilhouetteShape result = silhouette_to_polygon(image, options);
  for (std::string& error : result.errors) error = image_file.string() + ": " + error;
  return result;
}

}  // namespace agarre::sim
