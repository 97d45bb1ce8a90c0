// The OpenCV line charts of plot.hpp. Layout in pixels: a left margin for the tick labels and the
// rotated y label, a bottom one for the x ticks and label, a top one for the title.
#include "agarre/mission/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace agarre::mission {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kSmall = 0.42, kMedium = 0.5, kLarge = 0.65;
const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kAxis(90, 90, 90);

void text(cv::Mat& m, const std::string& s, cv::Point at, double scale, const cv::Scalar& color = kInk, int thickness = 1) {
  cv::putText(m, s, at, kFont, scale, color, thickness, cv::LINE_AA);
}

cv::Size text_size(const std::string& s, double scale, int thickness = 1) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, thickness, &baseline);
}

std::string tick_label(double v, double step) {
  char buffer[32];
  const int decimals = step >= 1 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buffer;
}

// The y label, drawn on its side.
void vertical_text(cv::Mat& m, const std::string& s, cv::Point centre) {
  const cv::Size size = text_size(s, kMedium);
  if (size.width <= 0) return;
  cv::Mat strip(size.height + 8, size.width + 4, CV_8UC3, cv::Scalar(255, 255, 255));
  text(strip, s, {2, size.height + 2}, kMedium);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  cv::Rect at(centre.x - turned.cols / 2, centre.y - turned.rows / 2, turned.cols, turned.rows);
  at &= cv::Rect(0, 0, m.cols, m.rows);
  if (at.area() > 0) turned(cv::Rect(0, 0, at.width, at.height)).copyTo(m(at));
}

std::pair<double, double> data_range(const PlotPanel& p, bool x_axis) {
  double lo = INFINITY, hi = -INFINITY;
  auto take = [&](double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  };
  for (const auto& l : p.lines)
    for (std::size_t k = 0; k < l.x.size() && k < l.y.size(); ++k)
      if (std::isfinite(l.x[k]) && std::isfinite(l.y[k])) take(x_axis ? l.x[k] : l.y[k]);
  for (const auto& m : p.markers) take(x_axis ? m.x : m.y);
  if (x_axis)
    for (const auto& b : p.bands) take(b.x0), take(b.x1);
  if (!std::isfinite(lo)) return {0.0, 1.0};
  if (hi - lo < 1e-12) return {lo - 0.5 * std::max(1e-3, std::abs(lo)), hi + 0.5 * std::max(1e-3, std::abs(hi))};
  if (!x_axis) {
    const double margin = 0.06 * (hi - lo);
    return {lo - margin, hi + margin};
  }
  return {lo, hi};
}

void draw_marker(cv::Mat& m, cv::Point at, MarkerShape shape, const cv::Scalar& color) {
  switch (shape) {
    case MarkerShape::circle: cv::circle(m, at, 6, color, 2, cv::LINE_AA); break;
    case MarkerShape::cross: cv::drawMarker(m, at, color, cv::MARKER_TILTED_CROSS, 13, 2, cv::LINE_AA); break;
    case MarkerShape::square: cv::drawMarker(m, at, color, cv::MARKER_SQUARE, 12, 2, cv::LINE_AA); break;
  }
}

}  // namespace

std::vector<double> nice_ticks(double low, double high) {
  std::vector<double> ticks;
  if (!(high > low) || !std::isfinite(low) || !std::isfinite(high)) return ticks;
  const double raw = (high - low) / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (f * magnitude >= raw) {
      step = f * magnitude;
      break;
    }
  for (double v = std::ceil(low / step) * step; v <= high + step * 1e-9 && ticks.size() < 20; v += step) ticks.push_back(v);
  return ticks;
}

cv::Scalar series_color(std::size_t k) {
  // Tableau-like palette, BGR.
  static const cv::Scalar palette[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44}, {40, 39, 214},
                                       {189, 103, 148}, {75, 86, 140}, {194, 119, 227}, {127, 127, 127}};
  return palette[k % (sizeof palette / sizeof palette[0])];
}

void draw_panel(cv::Mat& canvas, const cv::Rect& area, const PlotPanel& p) {
  const int left = 78, right = 14, top = 34, bottom = 50;
  const cv::Rect plot(area.x + left, area.y + top, std::max(10, area.width - left - right), std::max(10, area.height - top - bottom));
  const auto [x0, x1] = p.x_range ? *p.x_range : data_range(p, true);
  const auto [y0, y1] = p.y_range ? *p.y_range : data_range(p, false);
  auto px = [&, x0 = x0, x1 = x1](double x) { return plot.x + (x - x0) / (x1 - x0) * plot.width; };
  auto py = [&, y0 = y0, y1 = y1](double y) {
    const double f = (y - y0) / (y1 - y0);
    return p.y_down ? plot.y + f * plot.height : plot.y + plot.height - f * plot.height;
  };
  auto point = [&](double x, double y) { return cv::Point(cvRound(px(x)), cvRound(py(y))); };

  text(canvas, p.title, {area.x + left, area.y + 22}, kLarge, kInk, 1);
  // State bands, alternating shades, labelled at the top when there is room.
  for (std::size_t k = 0; k < p.bands.size(); ++k) {
    const auto& b = p.bands[k];
    const int a = std::clamp(cvRound(px(b.x0)), plot.x, plot.x + plot.width);
    const int z = std::clamp(cvRound(px(b.x1)), plot.x, plot.x + plot.width);
    if (z <= a) continue;
    canvas(cv::Rect(a, plot.y, z - a, plot.height)).setTo(k % 2 ? cv::Scalar(246, 240, 232) : cv::Scalar(232, 244, 246));
    cv::line(canvas, {a, plot.y}, {a, plot.y + plot.height}, cv::Scalar(200, 200, 200), 1);
    if (text_size(b.label, kSmall).width + 6 < z - a) text(canvas, b.label, {a + 3, plot.y + 14}, kSmall, cv::Scalar(110, 110, 110));
  }
  // Grid and ticks.
  const auto xt = nice_ticks(x0, x1), yt = nice_ticks(std::min(y0, y1), std::max(y0, y1));
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1, ys = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double v : xt) {
    const int x = cvRound(px(v));
    cv::line(canvas, {x, plot.y}, {x, plot.y + plot.height}, kGrid, 1);
    const std::string s = tick_label(v, xs);
    text(canvas, s, {x - text_size(s, kSmall).width / 2, plot.y + plot.height + 18}, kSmall);
  }
  for (double v : yt) {
    const int y = cvRound(py(v));
    cv::line(canvas, {plot.x, y}, {plot.x + plot.width, y}, kGrid, 1);
    const std::string s = tick_label(v, ys);
    text(canvas, s, {plot.x - 6 - text_size(s, kSmall).width, y + 5}, kSmall);
  }
  cv::rectangle(canvas, plot, kAxis, 1);
  // Lines, clipped to the plot box.
  cv::Mat inside = canvas(plot);
  const cv::Point shift(-plot.x, -plot.y);
  for (const auto& l : p.lines) {
    std::vector<cv::Point> run;
    auto flush = [&] {
      if (run.size() > 1) cv::polylines(inside, run, false, l.color, l.thickness, cv::LINE_AA);
      run.clear();
    };
    for (std::size_t k = 0; k < l.x.size() && k < l.y.size(); ++k) {
      if (!std::isfinite(l.x[k]) || !std::isfinite(l.y[k])) {
        flush();
        continue;
      }
      run.push_back(point(l.x[k], l.y[k]) + shift);
    }
    flush();
  }
  for (const auto& m : p.markers)
    if (std::isfinite(m.x) && std::isfinite(m.y)) draw_marker(inside, point(m.x, m.y) + shift, m.shape, m.color);
  // Axis labels.
  text(canvas, p.x_label, {plot.x + plot.width / 2 - text_size(p.x_label, kMedium).width / 2, area.y + area.height - 10}, kMedium);
  vertical_text(canvas, p.y_label, {area.x + 14, plot.y + plot.height / 2});
  // Legend, top right inside the plot.
  std::vector<std::pair<std::string, cv::Scalar>> entries;
  for (const auto& l : p.lines)
    if (!l.label.empty()) entries.emplace_back(l.label, l.color);
  for (const auto& e : p.extra_legend) entries.push_back(e);
  if (entries.empty()) return;
  int width = 0;
  for (const auto& e : entries) width = std::max(width, text_size(e.first, kSmall).width);
  const int row = 17;
  cv::Rect box(plot.x + plot.width - width - 44, plot.y + 22, width + 38, row * static_cast<int>(entries.size()) + 8);
  box &= plot;
  cv::Mat under = canvas(box);  // a light box over the grid, the lines faintly visible
  cv::addWeighted(under, 0.15, cv::Mat(under.size(), under.type(), cv::Scalar::all(255)), 0.85, 0.0, under);
  cv::rectangle(canvas, box, cv::Scalar(180, 180, 180), 1);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const int y = box.y + 13 + row * static_cast<int>(k);
    cv::line(canvas, {box.x + 6, y - 4}, {box.x + 26, y - 4}, entries[k].second, 3, cv::LINE_AA);
    text(canvas, entries[k].first, {box.x + 32, y}, kSmall);
  }
}

cv::Mat draw_figure(const std::string& title, const std::vector<PlotPanel>& panels, int columns, cv::Size panel_size) {
  columns = std::max(1, columns);
  const int rows = std::max(1, (static_cast<int>(panels.size()) + columns - 1) / columns);
  const int head = title.empty() ? 0 : 40;
  cv::Mat figure(head + rows * panel_size.height, columns * panel_size.width, CV_8UC3, cv::Scalar(255, 255, 255));
  if (head) text(figure, title, {16, 28}, 0.75, kInk, 2);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const int r = static_cast<int>(k) / columns, c = static_cast<int>(k) % columns;
    draw_panel(figure, cv::Rect(c * panel_size.width, head + r * panel_size.height, panel_size.width, panel_size.height), panels[k]);
  }
  return figure;
}

}  // namespace agarre::mission
