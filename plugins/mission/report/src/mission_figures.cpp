// The figures of a mission run (mission_figures.hpp), drawn with plot.hpp.
#include "agarre/mission/mission_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace agarre::mission {
namespace {

constexpr double kPi = 3.14159265358979323846;
const cv::Size kPanel(1100, 330);

std::vector<double> column(const SeriesTable& t, const std::string& name, std::vector<std::string>& missing) {
  const int k = t.column(name);
  if (k < 0) {
    missing.push_back(name);
    return {};
  }
  return t.numbers[static_cast<std::size_t>(k)];
}

// name_0 .. name_{n-1}, all or nothing.
std::vector<std::vector<double>> group(const SeriesTable& t, const std::string& name, int n, std::vector<std::string>& missing) {
  std::vector<std::vector<double>> out;
  for (int i = 0; i < n; ++i) {
    const int k = t.column(name + "_" + std::to_string(i));
    if (k < 0) {
      missing.push_back(name + "_0.." + std::to_string(n - 1));
      return {};
    }
    out.push_back(t.numbers[static_cast<std::size_t>(k)]);
  }
  return out;
}

std::vector<double> scaled(const std::vector<double>& v, double factor) {
  std::vector<double> out(v);
  for (double& x : out) x *= factor;
  return out;
}

PlotPanel time_panel(std::string title, std::string y_label, const std::vector<PlotBand>& bands) {
  PlotPanel p;
  p.title = std::move(title);
  p.x_label = "task time (s)";
  p.y_label = std::move(y_label);
  p.bands = bands;
  return p;
}

// A point's track in one image: target + error, NaN where either is absent.
std::vector<double> track(const std::vector<double>& target, const std::vector<double>& error) {
  std::vector<double> out(target.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = k < error.size() ? target[k] + error[k] : NAN;
  return out;
}

template <class Pick>
double first_finite(const std::vector<double>& u, const std::vector<double>& v, Pick pick, bool last) {
  const std::size_t n = std::min(u.size(), v.size());
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t k = last ? n - 1 - j : j;
    if (std::isfinite(u[k]) && std::isfinite(v[k])) return pick(k);
  }
  return NAN;
}

PlotPanel image_panel(const std::string& side, const std::vector<std::vector<double>>& target,
                      const std::vector<std::vector<double>>& error, int offset, cv::Size image) {
  PlotPanel p;
  p.title = side + " image";
  p.x_label = "u (px)";
  p.y_label = "v (px)";
  p.x_range = std::pair(0.0, static_cast<double>(image.width));
  p.y_range = std::pair(0.0, static_cast<double>(image.height));
  p.y_down = true;
  for (int point = 0; point < 2; ++point) {
    const auto u = track(target[2 * point], error[offset + 2 * point]);
    const auto v = track(target[2 * point + 1], error[offset + 2 * point + 1]);
    const cv::Scalar color = series_color(static_cast<std::size_t>(point));
    p.lines.push_back({"grasp point " + std::to_string(point + 1), u, v, color, 2});
    for (bool last : {false, true}) {
      const double x = first_finite(u, v, [&](std::size_t k) { return u[k]; }, last);
      const double y = first_finite(u, v, [&](std::size_t k) { return v[k]; }, last);
      p.markers.push_back({x, y, last ? MarkerShape::cross : MarkerShape::circle, color});
    }
    const auto& tu = target[2 * point];
    const auto& tv = target[2 * point + 1];
    p.markers.push_back({first_finite(tu, tv, [&](std::size_t k) { return tu[k]; }, true),
                         first_finite(tu, tv, [&](std::size_t k) { return tv[k]; }, true), MarkerShape::square, cv::Scalar(40, 40, 40)});
  }
  p.extra_legend = {{"o start, x end", cv::Scalar(160, 160, 160)}, {"[] target", cv::Scalar(40, 40, 40)}};
  return p;
}

std::string seconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f s", t);
  return buffer;
}

}  // namespace

MissionSeries mission_series(const SeriesTable& t) {
  MissionSeries s;
  s.cycle = column(t, "cycle", s.missing);
  s.time_s = column(t, "time_s", s.missing);
  s.screw = group(t, "velocity", 6, s.missing);
  s.error = group(t, "error", 8, s.missing);
  s.left_target = group(t, "left_target", 4, s.missing);
  s.right_target = group(t, "right_target", 4, s.missing);
  s.object_z = column(t, "object_2", s.missing);
  s.tcp_z = column(t, "tcp_2", s.missing);
  s.left_force = column(t, "left_force", s.missing);
  s.right_force = column(t, "right_force", s.missing);
  s.width = column(t, "width", s.missing);
  s.max_error = column(t, "max_error_px", s.missing);
  return s;
}

std::vector<PlotBand> state_bands(const RunReport& report, double end_time_s) {
  std::vector<PlotBand> bands;
  for (const auto& v : report.history) {
    const double end = v.left ? v.left_time_s : end_time_s;
    if (end > v.entered_time_s) bands.push_back({v.entered_time_s, end, v.state});
  }
  return bands;
}

cv::Mat velocity_screw_figure(const MissionSeries& s, const std::vector<PlotBand>& bands) {
  if (s.screw.empty()) return note_image("no velocity_0..5 columns in the series: the velocity screw is not plotted", {1100, 120});
  PlotPanel linear = time_panel("linear velocity v (end-effector frame)", "v (mm/s)", bands);
  PlotPanel angular = time_panel("angular velocity w (end-effector frame)", "w (deg/s)", bands);
  const char* axes[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    linear.lines.push_back({std::string("v") + axes[k], s.time_s, scaled(s.screw[k], 1e3), series_color(k), 2});
    angular.lines.push_back({std::string("w") + axes[k], s.time_s, scaled(s.screw[3 + k], 180.0 / kPi), series_color(k), 2});
  }
  return draw_figure("Velocity screw over time (cf. thesis figure 6.9)", {linear, angular}, 1, kPanel);
}

cv::Mat image_trajectories_figure(const MissionSeries& s, cv::Size image_size) {
  if (s.error.empty() || s.left_target.empty() || s.right_target.empty())
    return note_image("no error_0..7 / left_target_0..3 / right_target_0..3 columns: the image trajectories are not plotted",
                      {1100, 120});
  // Plot boxes in the image's aspect ratio: draw_panel's margins are 92 px across, 84 px down.
  const int width = 640;
  const cv::Size panel(width, 84 + (width - 92) * image_size.height / std::max(1, image_size.width));
  return draw_figure("Grasp points moving to their targets (cf. thesis figure 6.10)",
                     {image_panel("left", s.left_target, s.error, 0, image_size),
                      image_panel("right", s.right_target, s.error, 4, image_size)},
                     2, panel);
}

cv::Mat grasp_error_figure(const MissionSeries& s, const std::vector<PlotBand>& bands) {
  if (s.error.empty()) return note_image("no error_0..7 columns in the series: the grasp point errors are not plotted", {1100, 120});
  PlotPanel p = time_panel("grasp point to target distance", "distance (px)", bands);
  const char* names[] = {"left point 1", "left point 2", "right point 1", "right point 2"};
  for (int k = 0; k < 4; ++k) {
    std::vector<double> d(s.time_s.size());
    for (std::size_t i = 0; i < d.size(); ++i) d[i] = std::hypot(s.error[2 * k][i], s.error[2 * k + 1][i]);
    p.lines.push_back({names[k], s.time_s, d, series_color(k), 2});
  }
  return draw_figure("Grasp point errors over time", {p}, 1, kPanel);
}

cv::Mat height_force_figure(const MissionSeries& s, const std::vector<PlotBand>& bands) {
  std::vector<PlotPanel> panels;
  if (!s.object_z.empty() || !s.tcp_z.empty()) {
    PlotPanel h = time_panel("heights above the table (world z)", "height (mm)", bands);
    if (!s.object_z.empty()) h.lines.push_back({"object", s.time_s, scaled(s.object_z, 1e3), series_color(0), 2});
    if (!s.tcp_z.empty()) h.lines.push_back({"tool centre point", s.time_s, scaled(s.tcp_z, 1e3), series_color(7), 1});
    panels.push_back(std::move(h));
  }
  if (!s.left_force.empty() || !s.right_force.empty()) {
    PlotPanel f = time_panel("finger contact forces", "force (N)", bands);
    if (!s.left_force.empty()) f.lines.push_back({"left finger", s.time_s, s.left_force, series_color(1), 2});
    if (!s.right_force.empty()) f.lines.push_back({"right finger", s.time_s, s.right_force, series_color(2), 2});
    panels.push_back(std::move(f));
  }
  if (!s.width.empty()) {
    PlotPanel w = time_panel("gripper opening", "opening (mm)", bands);
    w.lines.push_back({"opening", s.time_s, scaled(s.width, 1e3), series_color(4), 2});
    panels.push_back(std::move(w));
  }
  if (panels.empty()) return note_image("no object_2, tcp_2, left_force, right_force or width columns: nothing to plot", {1100, 120});
  return draw_figure("Object height, finger forces and gripper opening", panels, 1, kPanel);
}

std::vector<KeyFrame> key_moments(const RunReport& report, long long last_cycle) {
  std::vector<KeyFrame> out{{"first frame, 0.00 s", 0, {}}};
  if (const StateVisit* v = first_visit(report, "final_close"))
    out.push_back({"converged, " + seconds(v->entered_time_s), v->entered_cycle, {}});
  if (const StateVisit* v = first_visit(report, "lift_verify"))
    out.push_back({"grasped, " + seconds(v->entered_time_s), v->entered_cycle, {}});
  const double end_time = report.task_time_s;
  out.push_back({(first_visit(report, "lift_verify") ? "lifted (last frame), " : "last frame, ") + seconds(end_time), last_cycle, {}});
  return out;
}

cv::Mat key_frame_strip(const std::vector<KeyFrame>& frames, int height) {
  const int caption = 34, gap = 8;
  std::vector<cv::Mat> scaled_frames;
  int width = gap;
  for (const auto& f : frames) {
    if (f.image.empty()) continue;
    cv::Mat colour = f.image;
    if (colour.channels() == 1) cv::cvtColor(f.image, colour, cv::COLOR_GRAY2BGR);
    cv::Mat s;
    cv::resize(colour, s, cv::Size(std::max(1, colour.cols * height / std::max(1, colour.rows)), height), 0, 0, cv::INTER_AREA);
    width += s.cols + gap;
    scaled_frames.push_back(s);
  }
  if (scaled_frames.empty()) return note_image("no video frames", {600, 80});
  cv::Mat strip(height + caption + gap, width, CV_8UC3, cv::Scalar(255, 255, 255));
  int x = gap, n = 0;
  for (const auto& f : frames) {
    if (f.image.empty()) continue;
    const cv::Mat& s = scaled_frames[static_cast<std::size_t>(n++)];
    s.copyTo(strip(cv::Rect(x, gap, s.cols, s.rows)));
    cv::putText(strip, f.caption + " (cycle " + std::to_string(f.cycle) + ")", {x + 4, gap + height + 24}, cv::FONT_HERSHEY_SIMPLEX,
                0.55, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    x += s.cols + gap;
  }
  return strip;
}

cv::Mat note_image(const std::string& text, cv::Size size) {
  cv::Mat m(size, CV_8UC3, cv::Scalar(245, 245, 245));
  cv::rectangle(m, cv::Rect(0, 0, size.width, size.height), cv::Scalar(180, 180, 180), 1);
  cv::putText(m, text, {14, size.height / 2 + 6}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(60, 60, 160), 1, cv::LINE_AA);
  return m;
}

}  // namespace agarre::mission
