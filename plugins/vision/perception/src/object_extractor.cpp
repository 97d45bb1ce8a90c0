// Object extraction (thesis §4.2.2, §4.2.4): contours from cv::findContours, grouped per
// object, oriented, smoothed and m-sampled; silhouette moments from the object's own contours.
#include "agarre/vision/object_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "image_checks.hpp"
#include "run_moments.hpp"

namespace agarre::vision {

namespace {

// Raster order: top row first, then leftmost.
bool raster_before(const cv::Point& a, const cv::Point& b) { return a.y < b.y || (a.y == b.y && a.x < b.x); }

cv::Point raster_first(const std::vector<cv::Point>& contour) {
  return *std::min_element(contour.begin(), contour.end(), raster_before);
}

// Starts the chain at its first pixel in raster order and makes it clockwise on the screen
// (positive shoelace sum with v down). OpenCV gives external contours the other way round
// and holes this way, but that is not documented, so the sign is checked for every contour.
void orient(std::vector<cv::Point>& contour) {
  std::rotate(contour.begin(), std::min_element(contour.begin(), contour.end(), raster_before), contour.end());
  if (signed_area(contour) < 0.0) std::reverse(contour.begin() + 1, contour.end());
}

// Pixels strictly inside a lattice polygon through pixel centres (Pick's theorem,
// A = I + B/2 - 1): for a hole's contour, traced on the object pixels around it, the number of
// background pixels in the hole.
double enclosed_pixels(const std::vector<cv::Point>& contour) {
  return std::abs(signed_area(contour)) - 0.5 * static_cast<double>(contour.size()) + 1.0;
}

// Moments of contours[0] drawn into `mask` (grown as needed), relative to the box's corner.
detail::RawMoments mask_moments(const std::vector<std::vector<cv::Point>>& contours, const cv::Rect& box,
                                cv::Mat& mask) {
  if (mask.rows < box.height || mask.cols < box.width) {
    mask.create(std::max(mask.rows, box.height), std::max(mask.cols, box.width), CV_8UC1);
  }
  cv::Mat silhouette = mask(cv::Rect(0, 0, box.width, box.height));
  silhouette.setTo(0);
  // Filling a zero-area chain draws exactly its pixels (the tests check it against the
  // connected component), and such an object has no holes.
  cv::drawContours(silhouette, contours, 0, 255, cv::FILLED, cv::LINE_8, cv::noArray(), 0, -box.tl());
  const cv::Moments m = cv::moments(silhouette, true);
  return detail::RawMoments{m.m00, m.m10, m.m01, m.m20, m.m11, m.m02};
}

template <typename Value>
void require(bool valid, const char* message, Value value) {
  if (valid) return;
  std::ostringstream out;
  out << message << value;
  throw std::invalid_argument(out.str());
}

}  // namespace

ObjectExtractor::ObjectExtractor(ExtractionParams params) : params_(params), smoother_(params.smoothing_sigma) {
  require(params.m >= 1 && params.m <= 1000, "m must be in [1, 1000], got ", params.m);
  require(params.min_object_area_px >= 0.0, "min_object_area_px must be at least 0, got ", params.min_object_area_px);
  require(params.min_hole_area_px >= 0.0, "min_hole_area_px must be at least 0, got ", params.min_hole_area_px);
  require(params.max_pixels >= 1, "max_pixels must be at least 1, got ", params.max_pixels);
}

ExtractionResult ObjectExtractor::extract(const cv::Mat& binary, ObjectList& objects) {
  return extract(binary, cv::Rect(0, 0, binary.cols, binary.rows), objects);
}

ExtractionResult ObjectExtractor::extract(const cv::Mat& binary, const cv::Rect& roi, ObjectList& objects) {
  objects.image_size = binary.size();
  objects.region = cv::Rect();
  const auto fail = [&](ExtractionStatus status, std::string reason) {
    objects.objects.clear();
    return ExtractionResult{false, status, std::move(reason)};
  };
  const detail::InputCheck check = detail::check_image(binary, roi, params_.max_pixels);
  if (check.problem) {
    switch (*check.problem) {
      case detail::InputProblem::empty: return fail(ExtractionStatus::empty_image, check.message);
      case detail::InputProblem::wrong_type: return fail(ExtractionStatus::wrong_type, check.message);
      case detail::InputProblem::too_large: return fail(ExtractionStatus::too_large, check.message);
      case detail::InputProblem::roi_outside_image: return fail(ExtractionStatus::roi_outside_image, check.message);
    }
  }
  if (binary.type() != CV_8UC1) {
    return fail(ExtractionStatus::wrong_type, "binary image type " + detail::type_name(binary.type()) +
                                                  " is not supported: give an 8-bit single-channel image "
                                                  "(CV_8UC1), non-zero for object pixels");
  }
  const cv::Rect region = check.region;
  objects.region = region;
  const cv::Mat window = binary(region);
  cv::findContours(window, raw_contours_, hierarchy_, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE, region.tl());

  externals_.clear();
  for (std::size_t i = 0; i < raw_contours_.size(); ++i) {
    if (hierarchy_[i][3] < 0) externals_.push_back(i);
  }
  if (externals_.size() == 1 && cv::boundingRect(raw_contours_[externals_[0]]) == region &&
      hierarchy_[externals_[0]][2] < 0 && cv::countNonZero(window) == region.area()) {
    return fail(ExtractionStatus::object_everywhere,
                "every pixel of the region " + detail::describe_region(region) +
                    " is object: there is no background to separate objects from (check the binarization polarity)");
  }
  // findContours meets external contours in raster order of their first pixels today, but
  // does not promise it: sort, so that the object order is part of this library's contract.
  std::sort(externals_.begin(), externals_.end(), [this](std::size_t a, std::size_t b) {
    return raster_before(raster_first(raw_contours_[a]), raster_first(raw_contours_[b]));
  });

  std::size_t count = 0;
  for (const std::size_t external : externals_) {
    if (count == objects.objects.size()) objects.objects.emplace_back();
    if (describe(external, region, objects.objects[count])) ++count;
  }
  objects.objects.resize(count);  // shrinking keeps the buffers of the objects that remain
  if (count == 0) {
    std::ostringstream reason;
    reason << "no object of at least " << params_.min_object_area_px << " pixels in the region "
           << detail::describe_region(region);
    return fail(ExtractionStatus::no_object, reason.str());
  }
  return ExtractionResult{true, ExtractionStatus::ok, {}};
}

bool ObjectExtractor::describe(std::size_t external, const cv::Rect& region, ObjectDescription& object) {
  const std::vector<cv::Point>& outline = raw_contours_[external];
  // Cheap rejection of specks before copying their contours: a lattice polygon encloses at most
  // A + B/2 + 1 pixels (Pick's theorem), and B is at most the chain length.
  if (std::abs(signed_area(outline)) + static_cast<double>(outline.size()) + 1.0 < params_.min_object_area_px) {
    return false;
  }

  holes_.clear();
  for (int child = hierarchy_[external][2]; child >= 0; child = hierarchy_[static_cast<std::size_t>(child)][0]) {
    const auto hole = static_cast<std::size_t>(child);
    if (enclosed_pixels(raw_contours_[hole]) >= params_.min_hole_area_px) holes_.push_back(hole);
  }
  std::sort(holes_.begin(), holes_.end(), [this](std::size_t a, std::size_t b) {
    return raster_before(raster_first(raw_contours_[a]), raster_first(raw_contours_[b]));
  });

  // The object alone, its contours oriented and starting at their raster-first pixels.
  const std::size_t contour_count = 1 + holes_.size();
  object_contours_.resize(contour_count);
  object_contours_[0].assign(outline.begin(), outline.end());
  for (std::size_t h = 0; h < holes_.size(); ++h) {
    const auto& hole = raw_contours_[holes_[h]];
    object_contours_[h + 1].assign(hole.begin(), hole.end());
  }
  for (auto& contour : object_contours_) orient(contour);

  const cv::Rect box = cv::boundingRect(outline);
  detail::RawMoments sums;
  if (outline.size() == 1 || signed_area(object_contours_[0]) != 0.0) {
    for (std::size_t c = 0; c < contour_count; ++c) {
      detail::add_run_ends(object_contours_[c], c > 0, box.tl(), sums);
    }
  } else {
    sums = mask_moments(object_contours_, box, mask_);  // one pixel wide everywhere: no orientation to rely on
  }
  if (sums.m00 < params_.min_object_area_px) return false;

  const cv::Point2d centre(sums.m10 / sums.m00, sums.m01 / sums.m00);
  object.moments = silhouette_moments(sums.m00, centre + cv::Point2d(box.tl()), sums.m20 - sums.m10 * centre.x,
                                      sums.m11 - sums.m10 * centre.y, sums.m02 - sums.m01 * centre.y);
  object.bounding_box = box;
  object.touches_border = box.x == region.x || box.y == region.y || box.br().x == region.br().x ||
                          box.br().y == region.br().y;
  object.contours.resize(contour_count);
  for (std::size_t c = 0; c < contour_count; ++c) {
    Contour& contour = object.contours[c];
    contour.internal = c > 0;
    smoother_.smooth(object_contours_[c], contour.points);
    set_m_samples(contour, params_.m);
  }
  return true;
}

}  // namespace agarre::vision
