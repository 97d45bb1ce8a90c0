// The figures of a mission run (issue 8, "what a run leaves") from its time series and report:
// the velocity screw over time with the states (thesis figure 6.9), the grasp points moving to
// their targets in the left and the right image (figure 6.10), the grasp point errors, the
// object's height and the finger forces, and a strip of key frames of the annotated video.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "agarre/mission/plot.hpp"
#include "agarre/mission/run_report.hpp"
#include "agarre/mission/series_table.hpp"

namespace agarre::mission {

// The columns the figures use, by the names tasks/grasp_mission.xml gives mission.csv_log;
// a group is empty when its columns are absent (its name is then in `missing`).
struct MissionSeries {
  std::vector<double> time_s, cycle;
  std::vector<std::vector<double>> screw;         // velocity_0..5: vx vy vz (m/s) wx wy wz (rad/s), end-effector frame
  std::vector<std::vector<double>> error;         // error_0..7: du1 dv1 du2 dv2 left, then right (px)
  std::vector<std::vector<double>> left_target;   // left_target_0..3: u1 v1 u2 v2 (px)
  std::vector<std::vector<double>> right_target;  // right_target_0..3
  std::vector<double> object_z, tcp_z;            // object_2, tcp_2 (m, world)
  std::vector<double> left_force, right_force;    // N
  std::vector<double> width, max_error;           // gripper opening (m); the law's largest error (px)
  std::vector<std::string> missing;
};

MissionSeries mission_series(const SeriesTable& table);

// The report's visits of states as bands, the last one up to `end_time_s`.
std::vector<PlotBand> state_bands(const RunReport& report, double end_time_s);

cv::Mat velocity_screw_figure(const MissionSeries& s, const std::vector<PlotBand>& bands);
// Left and right image, `image_size` px: the grasp points (target + error) from their first
// position (circle) to their last (cross), the targets (squares).
cv::Mat image_trajectories_figure(const MissionSeries& s, cv::Size image_size);
cv::Mat grasp_error_figure(const MissionSeries& s, const std::vector<PlotBand>& bands);
cv::Mat height_force_figure(const MissionSeries& s, const std::vector<PlotBand>& bands);

struct KeyFrame {
  std::string caption;
  long long cycle = 0;  // the frame index of the video (one frame per cycle)
  cv::Mat image;
};
// The key moments: first frame, convergence (final_close entered), grasp (lift_verify entered),
// end of the lift (the last visit left, or the last cycle). Images are not read here.
std::vector<KeyFrame> key_moments(const RunReport& report, long long last_cycle);
// The frames side by side (scaled to `height` px), captions under them.
cv::Mat key_frame_strip(const std::vector<KeyFrame>& frames, int height);

// A figure could not be made (its columns are missing): a small image saying so.
cv::Mat note_image(const std::string& text, cv::Size size);

}  // namespace agarre::mission
