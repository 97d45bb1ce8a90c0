// Line charts drawn with OpenCV (issue 8, "what a run leaves"): enough of a plotting library for
// the figures of a mission run (thesis figures 6.9, 6.10) without Python: panels with axes, nice
// ticks, labels, a legend, shaded intervals (the mission's states) and point markers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace agarre::mission {

struct PlotLine {
  std::string label;  // in the legend; empty: not listed
  std::vector<double> x, y;  // NaN in y breaks the line
  cv::Scalar color;
  int thickness = 2;
};

enum class MarkerShape { circle, cross, square };

struct PlotMarker {
  double x = 0, y = 0;
  MarkerShape shape = MarkerShape::circle;
  cv::Scalar color;
};

// A shaded x interval with its label at the top (a state of the mission).
struct PlotBand {
  double x0 = 0, x1 = 0;
  std::string label;
};

struct PlotPanel {
  std::string title, x_label, y_label;
  std::vector<PlotLine> lines;
  std::vector<PlotMarker> markers;
  std::vector<PlotBand> bands;
  // Fixed ranges (an image frame); otherwise from the data, with a margin.
  std::optional<std::pair<double, double>> x_range, y_range;
  bool y_down = false;  // image rows: v grows downwards
  std::vector<std::pair<std::string, cv::Scalar>> extra_legend;  // entries for markers
};

// Draws `panel` into `area` of `canvas` (8-bit BGR, white background expected).
void draw_panel(cv::Mat& canvas, const cv::Rect& area, const PlotPanel& panel);

// A white figure of `panels` stacked in `rows` x `columns`, each `panel_size`, under a title.
cv::Mat draw_figure(const std::string& title, const std::vector<PlotPanel>& panels, int columns, cv::Size panel_size);

// About five round tick values covering [low, high].
std::vector<double> nice_ticks(double low, double high);

// A qualitative colour of a series (BGR), k-th of a fixed palette.
cv::Scalar series_color(std::size_t k);

}  // namespace agarre::mission
