#include "agarre/grasp/grasp_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace agarre::grasp {
namespace {

// Sub-pixel placement: coordinates are passed to OpenCV in 1/16 px (contour points and
// contacts fall between pixel centres).
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

cv::Point fixed(cv::Point2d p) { return {cvRound(p.x * kScale), cvRound(p.y * kScale)}; }

void require_bgr(const cv::Mat& image, const char* what) {
  if (image.empty() || image.type() != CV_8UC3)
    throw std::invalid_argument(std::string(what) + ": needs a non-empty 8-bit BGR image");
}

const cv::Scalar& type_colour(GraspType type, const GraspDrawingStyle& style) {
  return type == GraspType::expansion ? style.expansion : style.squeezing;
}

}  // namespace

void draw_grasp_regions(cv::Mat& bgr, const GraspCandidates& candidates, const GraspDrawingStyle& style) {
  require_bgr(bgr, "draw_grasp_regions");
  std::vector<cv::Point> polyline;
  for (std::size_t r = 0; r < candidates.regions.size(); ++r) {
    const std::vector<cv::Point2d>& points = candidates.regions[r].points;
    if (points.empty()) continue;
    polyline.resize(points.size());
    std::transform(points.begin(), points.end(), polyline.begin(), fixed);
    const cv::Scalar& colour = style.region_palette[r % style.region_palette.size()];
    if (polyline.size() == 1) {
      cv::circle(bgr, polyline[0], static_cast<int>(style.region_thickness_px * kScale / 2), colour, cv::FILLED,
                 cv::LINE_AA, kShift);
      continue;
    }
    const cv::Point* data = polyline.data();
    const int count = static_cast<int>(polyline.size());
    cv::polylines(bgr, &data, &count, 1, false, colour, style.region_thickness_px, cv::LINE_AA, kShift);
  }
}

void draw_double_arrow(cv::Mat& bgr, cv::Point2d p1, cv::Point2d p2, const cv::Scalar& colour, int thickness_px,
                       const GraspDrawingStyle& style) {
  require_bgr(bgr, "draw_double_arrow");
  const double length = std::hypot(p2.x - p1.x, p2.y - p1.y);
  if (!(length > 0.0)) return;
  // Each head is a fraction of the half line it ends, at most a third of the whole line.
  const double tip = std::min(style.arrow_head_px, length / 3.0) / (length / 2.0);
  const cv::Point2d middle = (p1 + p2) * 0.5;
  cv::arrowedLine(bgr, fixed(middle), fixed(p1), colour, thickness_px, cv::LINE_AA, kShift, tip);
  cv::arrowedLine(bgr, fixed(middle), fixed(p2), colour, thickness_px, cv::LINE_AA, kShift, tip);
}

void draw_candidate_grasps(cv::Mat& bgr, const GraspCandidates& candidates, int max_count,
                           const GraspDrawingStyle& style) {
  require_bgr(bgr, "draw_candidate_grasps");
  const int available = static_cast<int>(candidates.candidates.size());
  const int count = max_count < 0 ? available : std::min(max_count, available);
  for (int i = count - 1; i >= 0; --i) {  // worst first, so that better ones end on top
    const GraspCandidate& c = candidates.candidates[static_cast<std::size_t>(i)];
    draw_double_arrow(bgr, c.point1, c.point2, type_colour(c.evaluation.type, style), style.candidate_thickness_px, style);
  }
}

void draw_selected_grasp(cv::Mat& bgr, const SelectedGrasp& grasp, const GraspDrawingStyle& style) {
  require_bgr(bgr, "draw_selected_grasp");
  draw_double_arrow(bgr, grasp.point1, grasp.point2, style.selected, style.selected_thickness_px, style);
  const int radius = static_cast<int>(std::lround(style.contact_radius_px * kScale));
  for (cv::Point2d p : {grasp.point1, grasp.point2}) {
    cv::circle(bgr, fixed(p), radius, style.contact, cv::FILLED, cv::LINE_AA, kShift);
    cv::circle(bgr, fixed(p), radius, style.selected, 1, cv::LINE_AA, kShift);
  }
}

void grasp_caption(const GraspCandidates* candidates, const SelectedGrasp* grasp, std::vector<std::string>& lines) {
  // Short lines: the viewer often shows small images (the MPEG-7 silhouettes are 256 px wide).
  char text[200];
  if (candidates != nullptr) {
    std::snprintf(text, sizeof text, "%s: %zu regions, %zu grasps", std::string(to_string(candidates->status)).c_str(),
                  candidates->regions.size(), candidates->candidates.size());
    lines.emplace_back(text);
  }
  if (grasp == nullptr) {
    lines.emplace_back("selected grasp: none");
    return;
  }
  for (std::string& line : evaluation_lines(*grasp)) lines.push_back(std::move(line));
}

void draw_grasp_legend(cv::Mat& bgr, const GraspDrawingStyle& style) {
  require_bgr(bgr, "draw_grasp_legend");
  struct Entry {
    const char* text;
    const cv::Scalar* colour;
    int thickness;
  };
  const Entry entries[] = {{"grasp region", &style.region_palette[0], style.region_thickness_px},
                           {"squeezing", &style.squeezing, style.candidate_thickness_px},
                           {"expansion", &style.expansion, style.candidate_thickness_px},
                           {"selected", &style.selected, style.selected_thickness_px}};
  constexpr int font = cv::FONT_HERSHEY_SIMPLEX;
  constexpr int margin_px = 4;
  constexpr int swatch_px = 18;
  int baseline = 0;
  const int text_height = cv::getTextSize("Ag", font, style.legend_font_scale, 1, &baseline).height;
  const int line_height = text_height + baseline + 3;
  int width = 0;
  for (const Entry& e : entries) width = std::max(width, cv::getTextSize(e.text, font, style.legend_font_scale, 1, &baseline).width);
  const int rows = static_cast<int>(std::size(entries));
  const cv::Rect wanted(0, bgr.rows - rows * line_height - 2 * margin_px, width + swatch_px + 3 * margin_px,
                        rows * line_height + 2 * margin_px);
  const cv::Rect band = wanted & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (band.empty()) return;
  cv::Mat area = bgr(band);
  cv::addWeighted(area, 1.0 - style.legend_band_opacity, cv::Mat(area.size(), area.type(), style.legend_band),
                  style.legend_band_opacity, 0.0, area);
  int y = wanted.y + margin_px + text_height;
  for (const Entry& e : entries) {
    const int mid = y - text_height / 2;
    cv::line(bgr, {margin_px, mid}, {margin_px + swatch_px, mid}, *e.colour, e.thickness, cv::LINE_AA);
    cv::putText(bgr, e.text, {2 * margin_px + swatch_px, y}, font, style.legend_font_scale, style.legend_text, 1, cv::LINE_AA);
    y += line_height;
  }
}

}  // namespace agarre::grasp
