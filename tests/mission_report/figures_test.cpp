// The figures of a run (mission_figures.hpp, plot.hpp) from the synthetic series: sizes, drawn
// content (not a blank canvas), the states' bands, and a note instead of a figure when columns
// are missing.
#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "agarre/mission/mission_figures.hpp"
#include "synthetic_run.hpp"

using namespace agarre::mission;

namespace {

struct Run {
  SeriesTable table;
  RunReport report;
  MissionSeries series;
};

Run synthetic() {
  Run r;
  r.table = std::get<SeriesTable>(parse_series_csv(test::synthetic_series(), "s.csv"));
  r.report = std::get<RunReport>(parse_run_report(test::synthetic_report(), "r.json"));
  r.series = mission_series(r.table);
  return r;
}

// Pixels that are neither white nor grey: drawn in colour.
int coloured_pixels(const cv::Mat& bgr) {
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::Mat saturated;
  cv::inRange(hsv, cv::Scalar(0, 120, 60), cv::Scalar(180, 255, 255), saturated);
  return cv::countNonZero(saturated);
}

}  // namespace

TEST_CASE("nice ticks are round and cover the range") {
  CHECK(nice_ticks(0, 10) == std::vector<double>{0, 2, 4, 6, 8, 10});
  const auto t = nice_ticks(-0.013, 0.052);
  REQUIRE(t.size() >= 3);
  CHECK(t.front() >= -0.013);
  CHECK(t.back() <= 0.052 + 1e-12);
  CHECK(nice_ticks(1, 1).empty());
}

TEST_CASE("the synthetic series has every column the figures use") {
  const Run r = synthetic();
  CHECK(r.series.missing.empty());
  CHECK(r.series.screw.size() == 6);
  CHECK(r.series.error.size() == 8);
  CHECK(r.series.time_s.size() == 100);
}

TEST_CASE("state bands follow the report's visits") {
  const Run r = synthetic();
  const auto bands = state_bands(r.report, 4.0);
  REQUIRE(bands.size() == 5);
  CHECK(bands[0].label == "pre_position");
  CHECK(bands[1].x0 == Approx(0.4));
  CHECK(bands[1].x1 == Approx(2.0));
  CHECK(bands[4].label == "succeeded");
  CHECK(bands[4].x1 == Approx(4.0));
}

TEST_CASE("the figures have their sizes and are drawn") {
  const Run r = synthetic();
  const auto bands = state_bands(r.report, 4.0);
  const cv::Mat screw = velocity_screw_figure(r.series, bands);
  CHECK(screw.cols == 1100);
  CHECK(screw.rows == 40 + 2 * 330);
  CHECK(coloured_pixels(screw) > 2000);
  const cv::Mat images = image_trajectories_figure(r.series, {640, 480});
  CHECK(images.cols == 2 * 640);
  CHECK(images.rows == 40 + 84 + (640 - 92) * 480 / 640);
  CHECK(coloured_pixels(images) > 500);
  const cv::Mat error = grasp_error_figure(r.series, bands);
  CHECK(error.size() == cv::Size(1100, 370));
  CHECK(coloured_pixels(error) > 1000);
  const cv::Mat height = height_force_figure(r.series, bands);
  CHECK(height.size() == cv::Size(1100, 40 + 3 * 330));
  CHECK(coloured_pixels(height) > 1000);
}

TEST_CASE("a figure whose columns are missing is a note") {
  auto table = std::get<SeriesTable>(parse_series_csv("cycle,time_s,x\n0,0,1\n1,0.04,2\n", "s.csv"));
  const MissionSeries s = mission_series(table);
  CHECK_FALSE(s.missing.empty());
  const cv::Mat screw = velocity_screw_figure(s, {});
  CHECK(screw.size() == cv::Size(1100, 120));
  CHECK(image_trajectories_figure(s, {640, 480}).size() == cv::Size(1100, 120));
}

TEST_CASE("key moments and the key frame strip") {
  const Run r = synthetic();
  auto frames = key_moments(r.report, 99);
  REQUIRE(frames.size() == 4);
  CHECK(frames[0].cycle == 0);
  CHECK(frames[1].cycle == 50);
  CHECK(frames[2].cycle == 75);
  CHECK(frames[3].cycle == 99);
  for (auto& f : frames) f.image = cv::Mat(480, 1288, CV_8UC3, cv::Scalar(30, 90, 200));
  frames[2].image = cv::Mat(480, 1288, CV_8UC1, cv::Scalar(100));  // grey frames are converted
  const cv::Mat strip = key_frame_strip(frames, 120);
  CHECK(strip.rows == 120 + 34 + 8);
  CHECK(strip.cols == 8 + 4 * (322 + 8));
  CHECK(key_frame_strip({}, 120).size() == cv::Size(600, 80));
}
