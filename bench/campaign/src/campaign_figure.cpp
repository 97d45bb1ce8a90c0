#include "agarre/campaign/campaign_figure.hpp"

#include <algorithm>
#include <limits>

#include "agarre/mission/plot.hpp"

namespace agarre::campaign {

namespace {

using mission::PlotLine;
using mission::PlotMarker;
using mission::PlotPanel;

// A marker at (x, rate) and a vertical line over the interval, in percent.
void add_rate(PlotPanel& panel, double x, const Tally& t, const cv::Scalar& color) {
  const double rate = t.missions > 0 ? 100.0 * t.successes / t.missions : 0.0;
  panel.markers.push_back({x, rate, mission::MarkerShape::circle, color});
  panel.lines.push_back({"", {x, x}, {100.0 * t.interval.low, 100.0 * t.interval.high}, color, 2});
}

PlotPanel method_rates(const Summary& summary, const std::vector<std::string>& methods) {
  PlotPanel panel;
  panel.title = "Success rate per method, 95 % Wilson interval";
  panel.x_label = "method (" + [&] {
    std::string names;
    for (std::size_t k = 0; k < methods.size(); ++k) names += (k ? ", " : "") + std::to_string(k + 1) + " " + methods[k];
    return names;
  }() + ")";
  panel.y_label = "succeeded, %";
  panel.x_range = std::pair{0.5, methods.size() + 0.5};
  panel.y_range = std::pair{0.0, 100.0};
  for (std::size_t k = 0; k < methods.size(); ++k)
    for (const Tally& t : summary.overall)
      if (t.method == methods[k]) {
        add_rate(panel, static_cast<double>(k + 1), t, mission::series_color(k));
        panel.extra_legend.emplace_back(methods[k] + " " + std::to_string(t.successes) + "/" + std::to_string(t.missions),
                                        mission::series_color(k));
      }
  return panel;
}

PlotPanel object_rates(const Summary& summary, const std::vector<std::string>& methods) {
  PlotPanel panel;
  panel.title = "Success rate per object (objects in the order of summary.md)";
  panel.x_label = "object";
  panel.y_label = "succeeded, %";
  panel.y_range = std::pair{0.0, 100.0};
  for (std::size_t k = 0; k < methods.size(); ++k) {
    int index = 0;
    const double offset = methods.size() > 1 ? 0.25 * (static_cast<double>(k) - 0.5 * (methods.size() - 1)) : 0.0;
    for (const Tally& t : summary.per_object)
      if (t.method == methods[k]) add_rate(panel, ++index + offset, t, mission::series_color(k));
    panel.x_range = std::pair{0.0, index + 1.0};
    panel.extra_legend.emplace_back(methods[k], mission::series_color(k));
  }
  return panel;
}

PlotPanel wall_times(const std::vector<MissionResult>& results, const std::vector<std::string>& methods) {
  PlotPanel panel;
  panel.title = "Wall time of each mission, sorted";
  panel.x_label = "fraction of the method's missions";
  panel.y_label = "wall time, s";
  panel.x_range = std::pair{0.0, 1.0};
  for (std::size_t k = 0; k < methods.size(); ++k) {
    std::vector<double> times;
    for (const MissionResult& r : results)
      if (r.mission.method == methods[k]) times.push_back(r.wall_time_s);
    if (times.empty()) continue;
    std::sort(times.begin(), times.end());
    PlotLine line{methods[k] + " (median " + std::to_string(static_cast<int>(median(times) + 0.5)) + " s)", {}, {},
                  mission::series_color(k), 2};
    for (std::size_t i = 0; i < times.size(); ++i) {
      line.x.push_back((i + 0.5) / static_cast<double>(times.size()));
      line.y.push_back(times[i]);
    }
    panel.lines.push_back(std::move(line));
  }
  return panel;
}

}  // namespace

cv::Mat campaign_figure(const std::string& title, const Summary& summary, const std::vector<MissionResult>& results,
                        const std::vector<std::string>& methods) {
  return mission::draw_figure(title, {method_rates(summary, methods), wall_times(results, methods), object_rates(summary, methods)},
                              1, cv::Size(1100, 330));
}

}  // namespace agarre::campaign
