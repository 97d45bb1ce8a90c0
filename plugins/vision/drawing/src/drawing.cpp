// Annotation layers. Lines are anti-aliased and placed with sub-pixel precision: contour
// points are pixel centres with fractional coordinates after smoothing, and rounding them
// would shift a drawn outline by up to half a pixel.
#include "agarre/vision/drawing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace agarre::vision {

namespace {

// OpenCV's fixed-point drawing: coordinates are multiplied by 2^kShift.
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

cv::Point fixed(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x * kScale)), static_cast<int>(std::lround(p.y * kScale))};
}

void line(cv::Mat& bgr, const cv::Point2d& a, const cv::Point2d& b, const cv::Scalar& colour, int thickness) {
  cv::line(bgr, fixed(a), fixed(b), colour, thickness, cv::LINE_AA, kShift);
}

// Segment by segment rather than cv::polylines: no point buffer to convert into.
void draw_closed(cv::Mat& bgr, const Contour& contour, const cv::Scalar& colour, int thickness) {
  const auto& pts = contour.points;
  if (pts.size() == 1) {
    cv::circle(bgr, fixed(pts[0]), static_cast<int>(std::lround(0.5 * thickness * kScale)), colour, cv::FILLED,
               cv::LINE_AA, kShift);
    return;
  }
  for (std::size_t i = 0; i < pts.size(); ++i) line(bgr, pts[i], pts[(i + 1) % pts.size()], colour, thickness);
}

void draw_reference_points(cv::Mat& bgr, const Contour& contour, const DrawingStyle& style) {
  const int radius = static_cast<int>(std::lround(style.reference_point_radius_px * kScale));
  for (int ref = 0; ref < contour.reference_count(); ++ref)
    cv::circle(bgr, fixed(contour.reference_point(ref)), radius, style.reference_point, cv::FILLED, cv::LINE_AA, kShift);
}

// The box around pixels x .. x + width - 1: its lines run through the outer pixels' centres.
void draw_box(cv::Mat& bgr, const cv::Rect& box, const cv::Scalar& colour, int thickness) {
  if (box.empty()) return;
  cv::rectangle(bgr, box.tl(), box.br() - cv::Point(1, 1), colour, thickness, cv::LINE_8);
}

void require_bgr(const cv::Mat& bgr, const char* function) {
  if (bgr.type() != CV_8UC3)
    throw std::invalid_argument(std::string(function) + ": the image to draw on must be BGR (CV_8UC3); convert it with to_colour()");
}

}  // namespace

void to_colour(const cv::Mat& in, cv::Mat& bgr) {
  if (in.empty()) throw std::invalid_argument("to_colour: the image is empty");
  switch (in.type()) {
    case CV_8UC1: cv::cvtColor(in, bgr, cv::COLOR_GRAY2BGR); break;
    case CV_8UC3: in.copyTo(bgr); break;
    case CV_8UC4: cv::cvtColor(in, bgr, cv::COLOR_BGRA2BGR); break;
    default:
      throw std::invalid_argument("to_colour: unsupported image type " + cv::typeToString(in.type()) +
                                  " (valid: 8-bit grey CV_8UC1, BGR CV_8UC3 or BGRA CV_8UC4)");
  }
}

void draw_objects(cv::Mat& bgr, const ObjectList& objects, const DrawingStyle& style) {
  require_bgr(bgr, "draw_objects");
  for (const ObjectDescription& object : objects.objects) {
    for (const Contour& contour : object.contours) {
      const cv::Scalar& colour =
          contour.internal ? style.hole_contour : (object.touches_border ? style.border_object : style.external_contour);
      draw_closed(bgr, contour, colour, style.line_thickness_px);
    }
    if (!style.draw_reference_points) continue;
    for (const Contour& contour : object.contours) draw_reference_points(bgr, contour, style);
  }
}

void draw_selected_object(cv::Mat& bgr, const ObjectDescription& object, const DrawingStyle& style) {
  require_bgr(bgr, "draw_selected_object");
  if (style.draw_bounding_box) draw_box(bgr, object.bounding_box, style.bounding_box, style.line_thickness_px);
  for (const Contour& contour : object.contours) draw_closed(bgr, contour, style.selected_object, style.selected_thickness_px);
  // Again on top of the highlight, which would hide those draw_objects() drew.
  if (style.draw_reference_points)
    for (const Contour& contour : object.contours) draw_reference_points(bgr, contour, style);

  const SilhouetteMoments& m = object.moments;
  if (m.area_px2 <= 0.0) return;
  const cv::Point2d c = m.centroid;
  if (style.draw_axes) {
    // The spread along the minimum-inertia axis is the inertia about the other one.
    const double along_min_axis_px = style.axis_half_length_sd * std::sqrt(std::max(m.inertia_max, 0.0) / m.area_px2);
    const double along_max_axis_px = style.axis_half_length_sd * std::sqrt(std::max(m.inertia_min, 0.0) / m.area_px2);
    if (m.axes_defined) {
      line(bgr, c - m.min_inertia_axis * along_min_axis_px, c + m.min_inertia_axis * along_min_axis_px,
           style.min_inertia_axis, style.selected_thickness_px);
      line(bgr, c - m.max_inertia_axis * along_max_axis_px, c + m.max_inertia_axis * along_max_axis_px,
           style.max_inertia_axis, style.selected_thickness_px);
    } else {
      cv::circle(bgr, fixed(c), static_cast<int>(std::lround(along_min_axis_px * kScale)), style.min_inertia_axis,
                 style.line_thickness_px, cv::LINE_AA, kShift);
    }
  }
  // The cross is turned 45 degrees from the inertia axes so that it never hides them.
  const double h = style.centroid_cross_half_px * std::sqrt(0.5);
  const cv::Point2d arm1 = (m.min_inertia_axis + m.max_inertia_axis) * h;
  const cv::Point2d arm2 = (m.min_inertia_axis - m.max_inertia_axis) * h;
  line(bgr, c - arm1, c + arm1, style.centroid, style.selected_thickness_px);
  line(bgr, c - arm2, c + arm2, style.centroid, style.selected_thickness_px);
}

void draw_region_of_interest(cv::Mat& bgr, const cv::Rect& roi, const DrawingStyle& style) {
  require_bgr(bgr, "draw_region_of_interest");
  draw_box(bgr, roi, style.region_of_interest, style.line_thickness_px);
}

void draw_caption(cv::Mat& bgr, std::span<const std::string> lines, const DrawingStyle& style) {
  require_bgr(bgr, "draw_caption");
  if (lines.empty()) return;
  constexpr int font = cv::FONT_HERSHEY_SIMPLEX;
  constexpr int margin_px = 4;
  int baseline = 0;
  const int text_height = cv::getTextSize("Ag", font, style.caption_font_scale, 1, &baseline).height;
  const int line_height = text_height + baseline + 2;
  int width = 0;
  for (const std::string& text : lines)
    width = std::max(width, cv::getTextSize(text, font, style.caption_font_scale, 1, &baseline).width);

  const cv::Rect band = cv::Rect(0, 0, width + 2 * margin_px, static_cast<int>(lines.size()) * line_height + margin_px) &
                        cv::Rect(0, 0, bgr.cols, bgr.rows);
  // Blend in place: an expression such as 0.4 * band + 0.6 * colour would allocate.
  const double keep = 1.0 - style.caption_band_opacity;
  for (int y = band.y; y < band.y + band.height; ++y) {
    auto* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = band.x; x < band.x + band.width; ++x)
      for (int k = 0; k < 3; ++k)
        row[x][k] = cv::saturate_cast<uchar>(keep * row[x][k] + style.caption_band_opacity * style.caption_band[k]);
  }
  int y = margin_px + text_height;
  for (const std::string& text : lines) {
    cv::putText(bgr, text, {margin_px, y}, font, style.caption_font_scale, style.caption_text, 1, cv::LINE_AA);
    y += line_height;
  }
}

}  // namespace agarre::vision
