// Writes the report of a run folder (report_writer.hpp): read both files first, so that a bad file
// leaves nothing half-written, then the figures, the key frames and the page.
#include "agarre/mission/report_writer.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "agarre/mission/mission_figures.hpp"
#include "agarre/mission/report_page.hpp"

namespace agarre::mission {
namespace {

namespace fs = std::filesystem;

std::string find_video(const ReportOptions& o) {
  if (!o.video.empty()) return o.video;
  std::error_code ec;
  if (fs::is_regular_file(fs::path(o.dir) / "mission.avi", ec)) return (fs::path(o.dir) / "mission.avi").string();
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(o.dir, ec))
    if (e.path().extension() == ".avi") found.push_back(e.path().string());
  std::sort(found.begin(), found.end());
  return found.empty() ? std::string() : found.front();
}

// The frames of the key moments; frames past the video's end are left empty.
void read_frames(const std::string& video, std::vector<KeyFrame>& frames, std::vector<std::string>& notes) {
  cv::VideoCapture capture(video);
  if (!capture.isOpened()) {
    notes.push_back(video + ": cannot be opened as a video; no key frames");
    return;
  }
  long long index = 0;
  cv::Mat frame, previous;
  std::size_t next = 0;
  std::vector<KeyFrame*> wanted;
  for (auto& f : frames) wanted.push_back(&f);
  std::sort(wanted.begin(), wanted.end(), [](const KeyFrame* a, const KeyFrame* b) { return a->cycle < b->cycle; });
  while (next < wanted.size() && capture.read(frame)) {
    while (next < wanted.size() && wanted[next]->cycle <= index) wanted[next++]->image = frame.clone();
    previous = frame;
    ++index;
  }
  // The last moment may be the last cycle, one past the last frame written.
  for (; next < wanted.size(); ++next)
    if (!previous.empty()) {
      wanted[next]->image = previous.clone();
      wanted[next]->cycle = index - 1;
    }
}

}  // namespace

ReportResult write_mission_report(const ReportOptions& o) {
  ReportResult result;
  std::error_code ec;
  if (!fs::is_directory(o.dir, ec)) {
    result.error = o.dir + ": no such folder (give the folder `agarre run --out DIR` wrote)";
    return result;
  }
  const fs::path dir(o.dir);
  // A run that was killed leaves its series as series.csv.partial (possibly cut in a row) and
  // no report.json: the page is made from what is whole, and says so (docs/reliability.md).
  const bool cut = !fs::exists(dir / "series.csv", ec) && fs::exists(dir / "series.csv.partial", ec);
  const std::string series_name = cut ? "series.csv.partial" : "series.csv";
  const std::string series_file = (dir / series_name).string(), report_file = (dir / "report.json").string();
  auto table = cut ? read_series_csv_whole_rows(series_file) : read_series_csv(series_file);
  if (auto* e = std::get_if<std::string>(&table)) {
    result.error = *e;
    return result;
  }
  if (cut) result.notes.push_back(series_file + ": the run did not finish writing its series (killed?): read up to its last whole row");
  std::variant<RunReport, std::string> report = RunReport{};
  if (cut && !fs::exists(report_file, ec)) {
    std::get<RunReport>(report).reason = "the run ended without writing report.json (killed?)";
    result.notes.push_back(report_file + ": missing: the run was stopped before it ended; states and signals are not known");
  } else {
    report = read_run_report(report_file);
  }
  if (auto* e = std::get_if<std::string>(&report)) {
    result.error = *e;
    return result;
  }
  const SeriesTable& t = std::get<SeriesTable>(table);
  const RunReport& r = std::get<RunReport>(report);
  const MissionSeries s = mission_series(t);
  if (!s.missing.empty()) {
    std::string list;
    for (const auto& m : s.missing) list += (list.empty() ? "" : ", ") + m;
    result.notes.push_back(series_file + " has no column(s) " + list + ": the figures that need them say so");
  }
  const double end_time = s.time_s.empty() ? r.task_time_s : std::max(r.task_time_s, s.time_s.back());
  const auto bands = state_bands(r, end_time);

  fs::create_directories(dir / "plots", ec);
  PageContent page;
  page.report = r;
  page.series_file = series_name;
  page.report_file = "report.json";
  page.series_rows = t.rows();
  page.grasp = grasp_summary(t, s, r);
  auto save = [&](const std::string& name, const cv::Mat& image, const std::string& caption) {
    const fs::path file = dir / "plots" / name;
    bool ok = false;
    try {
      ok = !image.empty() && cv::imwrite(file.string(), image);
    } catch (const cv::Exception& e) {
      result.notes.push_back(file.string() + ": " + e.what());
    }
    if (!ok) {
      result.notes.push_back(file.string() + ": could not be written");
      return;
    }
    result.written.push_back(file.string());
    if (!caption.empty()) page.figures.push_back({"plots/" + name, caption});
  };
  save("velocity_screw.png", velocity_screw_figure(s, bands),
       "Velocity screw sent to the arm (after arbitration and the safety guard), end-effector frame; shaded: the mission's states.");
  save("image_trajectories.png", image_trajectories_figure(s, o.image_size),
       "Grasp points (target + error of the control law) in the left and the right image, from the start of the approach (circle) "
       "to its end (cross), and their targets (squares).");
  save("grasp_error.png", grasp_error_figure(s, bands), "Distance of each grasp point to its target, in each image (px).");
  save("height_forces.png", height_force_figure(s, bands),
       "Object height (ground truth) and tool height; the fingers' contact forces; the gripper's opening.");

  const std::string video = find_video(o);
  if (video.empty()) {
    result.notes.push_back(o.dir + ": no video (*.avi): no key frames");
  } else {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_ERROR);
    page.video_file = fs::relative(video, dir, ec).string();
    if (ec || page.video_file.empty()) page.video_file = video;
    const long long last_cycle = t.rows() ? static_cast<long long>(s.cycle.back()) : std::max(0LL, r.cycles - 1);
    auto frames = key_moments(r, last_cycle);
    read_frames(video, frames, result.notes);
    const char* names[] = {"frame_first.png", "frame_converged.png", "frame_grasped.png", "frame_lifted.png"};
    for (std::size_t k = 0; k < frames.size(); ++k) {
      if (frames[k].image.empty()) continue;
      // The file is named by the moment, not its position: a failed run has fewer moments.
      const std::string& c = frames[k].caption;
      const char* name = k == 0 ? names[0] : c.rfind("converged", 0) == 0 ? names[1] : c.rfind("grasped", 0) == 0 ? names[2] : names[3];
      save(name, frames[k].image, "");
    }
    if (std::any_of(frames.begin(), frames.end(), [](const KeyFrame& f) { return !f.image.empty(); }))
      save("key_frames.png", key_frame_strip(frames, o.key_frame_height),
           "Key frames of the annotated stereo video (left | right): first frame, convergence, grasp, lift.");
  }
  page.notes = result.notes;
  result.index_file = (dir / "index.html").string();
  std::ofstream html(result.index_file);
  if (!html || !(html << index_html(page))) {
    result.error = result.index_file + ": cannot be written";
    return result;
  }
  result.written.push_back(result.index_file);

  // The mission in one JSON file: outcome and reason, the states with their times and events,
  // the grasp chosen with its evaluation (the rows of the page's grasp table).
  nlohmann::json summary{{"task", r.task}, {"outcome", r.outcome}, {"reason", r.reason},
                         {"task_time_s", r.task_time_s}, {"wall_time_s", r.wall_time_s}};
  summary["states"] = nlohmann::json::array();
  for (const StateVisit& v : r.history) {
    nlohmann::json state{{"state", v.state}, {"entered_s", v.entered_time_s}};
    if (v.left) {
      state["left_s"] = v.left_time_s;
      state["event"] = v.event;
      state["to"] = v.to;
      state["detail"] = v.detail;
    }
    summary["states"].push_back(std::move(state));
  }
  summary["grasp"] = nlohmann::json::object();
  for (const auto& [what, value] : page.grasp) summary["grasp"][what] = value;
  const std::string summary_file = (dir / "mission_summary.json").string();
  std::ofstream json(summary_file);
  if (!json || !(json << summary.dump(2) << "\n")) {
    result.error = summary_file + ": cannot be written";
    return result;
  }
  result.written.push_back(summary_file);
  return result;
}

}  // namespace agarre::mission
