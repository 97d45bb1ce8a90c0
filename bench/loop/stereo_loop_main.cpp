// agarre-bench-stereo-loop: the approach's closed loop per stereo frame (stereo_loop.hpp) on
// every silhouette of a folder (the 700 MPEG-7 images of the test data), each rendered in a
// synthetic stereo pair that approaches it. Writes one CSV row per frame and prints the
// distribution of the per-frame time (median, 99th percentile, worst) with the worst frames.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "agarre/vision/calibration_io_xml.hpp"
#include "agarre/vision/planar_view.hpp"
#include "agarre/vision/silhouette.hpp"
#include "stereo_loop.hpp"

namespace {

using namespace agarre;
namespace fs = std::filesystem;

struct Options {
  fs::path images;
  fs::path repo = ".";
  fs::path out = "stereo_loop.csv";
  int frames = 48;
  int limit = 0;
  double size_m = 0.10;  // the campaign's rule: longest side 10 cm
};

struct Row {
  std::string image;
  int frame = 0;
  bench::FrameOutcome outcome;
};

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto at = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size()))) - 1;
  return values[std::min(at, values.size() - 1)];
}

// Frame k of the approach: the camera descends from 37 to 22 cm above the object (the object
// grows to about 300 px), which drifts and turns 0.5 deg per frame; its centroid between the two
// cameras. With 48 frames the descent is 3.1 mm per frame: the law's speed limit (8 cm/s) at 25 Hz.
vision::PlanarPose pose_at(int frame, int frames, double& depth_m) {
  const double t = frames > 1 ? static_cast<double>(frame) / (frames - 1) : 0.0;
  depth_m = 0.37 - 0.15 * t;
  return {0.03 + 0.004 * t, 0.003 * t, (0.5 * frame) * std::numbers::pi / 180.0};
}

std::vector<Row> run_image(const fs::path& file, const Options& o, const vision::StereoCalibration& calibration,
                           bench::LoopPerception& perception) {
  std::vector<Row> rows;
  const vision::SilhouetteLoad load = vision::load_silhouette(file, o.size_m, 1e-4);
  if (!load.silhouette) {
    std::fprintf(stderr, "%s\n", load.error.c_str());
    return rows;
  }
  const vision::StereoHead& head = calibration.head;
  const cv::Size size(head.left.width_px, head.left.height_px);
  vision::Appearance appearance;
  appearance.noise_sigma = 3.0;
  vision::PlanarViewRenderer left_renderer(*load.silhouette, size, appearance);
  vision::PlanarViewRenderer right_renderer(*load.silhouette, size, appearance);
  bench::StereoLoop loop(calibration, o.repo / "plugins/control/data/sim_grasp_landmark.xml", perception);
  cv::RNG rng(static_cast<std::uint64_t>(std::hash<std::string>{}(file.filename().string())));
  cv::Mat left, right;
  for (int k = 0; k < o.frames; ++k) {
    double depth = 0.0;
    const vision::PlanarPose pose = pose_at(k, o.frames, depth);
    const auto to_left = vision::silhouette_to_image(head, vision::CameraSide::left, *load.silhouette, pose, depth);
    const auto to_right = vision::silhouette_to_image(head, vision::CameraSide::right, *load.silhouette, pose, depth);
    if (!to_left || !to_right) break;
    left_renderer.render(*to_left, {}, rng, left);
    right_renderer.render(*to_right, {}, rng, right);
    rows.push_back({file.filename().string(), k, loop.step(left, right)});
  }
  return rows;
}

void write_csv(const fs::path& out, const std::vector<Row>& rows) {
  std::ofstream csv(out);
  csv << "image,frame,contour_points,searched,tracked,stereo_ok,has_target,total_ms";
  for (int s = 0; s < bench::kLoopStages; ++s) csv << ',' << bench::to_string(static_cast<bench::LoopStage>(s)) << "_ms";
  csv << ",failure\n";
  for (const Row& row : rows) {
    const bench::FrameOutcome& f = row.outcome;
    csv << row.image << ',' << row.frame << ',' << f.left_contour_points << ',' << f.searched << ',' << f.tracked << ','
        << f.stereo_ok << ',' << f.has_target << ',' << f.total_ms;
    for (double ms : f.stage_ms) csv << ',' << ms;
    std::string failure = f.failure;
    std::replace(failure.begin(), failure.end(), '"', '\'');
    csv << ",\"" << failure << "\"\n";
  }
}

void print_summary(const std::vector<Row>& rows, int images) {
  std::vector<double> totals;
  std::array<std::vector<double>, bench::kLoopStages> stages;
  int tracked = 0, with_target = 0;
  for (const Row& row : rows) {
    totals.push_back(row.outcome.total_ms);
    for (int s = 0; s < bench::kLoopStages; ++s) stages[s].push_back(row.outcome.stage_ms[s]);
    tracked += row.outcome.tracked, with_target += row.outcome.has_target;
  }
  std::printf("%d images, %zu stereo frames: %d with a grasp, %d with a target\n", images, rows.size(), tracked,
              with_target);
  std::printf("per frame: median %.3f ms, p99 %.3f ms, worst %.3f ms\n", percentile(totals, 0.5),
              percentile(totals, 0.99), percentile(totals, 1.0));
  std::printf("%-18s %10s %10s %10s\n", "stage", "median", "p99", "worst");
  for (int s = 0; s < bench::kLoopStages; ++s)
    std::printf("%-18s %10.3f %10.3f %10.3f\n", bench::to_string(static_cast<bench::LoopStage>(s)),
                percentile(stages[s], 0.5), percentile(stages[s], 0.99), percentile(stages[s], 1.0));
  std::vector<const Row*> worst;
  for (const Row& row : rows) worst.push_back(&row);
  const std::size_t shown = std::min<std::size_t>(5, worst.size());
  std::partial_sort(worst.begin(), worst.begin() + static_cast<long>(shown), worst.end(),
                    [](const Row* a, const Row* b) { return a->outcome.total_ms > b->outcome.total_ms; });
  std::printf("worst frames:\n");
  for (std::size_t i = 0; i < shown; ++i) {
    const Row& r = *worst[i];
    int slowest = 0;
    for (int s = 1; s < bench::kLoopStages; ++s)
      if (r.outcome.stage_ms[s] > r.outcome.stage_ms[slowest]) slowest = s;
    std::printf("  %s frame %d: %.3f ms (%d contour points%s), mostly %s %.3f ms\n", r.image.c_str(), r.frame,
                r.outcome.total_ms, r.outcome.left_contour_points, r.outcome.searched ? ", searched" : "",
                bench::to_string(static_cast<bench::LoopStage>(slowest)), r.outcome.stage_ms[slowest]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"agarre-bench-stereo-loop: the approach's loop per stereo frame over a folder of silhouettes"};
  app.add_option("--images", o.images, "Folder of binary silhouette images (non-zero = object)")->required()->check(CLI::ExistingDirectory);
  app.add_option("--repo", o.repo, "The agarre repository (calibration, landmark)")->capture_default_str();
  app.add_option("--out", o.out, "CSV file, one row per stereo frame")->capture_default_str();
  app.add_option("--frames", o.frames, "Stereo frames per silhouette")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--limit", o.limit, "Only the first N images in name order (0: all)")->capture_default_str();
  app.add_option("--size", o.size_m, "Longest side of each silhouette, m")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const auto read = vision::read_stereo_calibration_xml(o.repo / "plugins/vision/camera/data/sim_stereo_head.xml");
  if (!read.ok()) {
    for (const std::string& e : read.errors()) std::fprintf(stderr, "%s\n", e.c_str());
    return 1;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(o.images))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (o.limit > 0 && static_cast<int>(files.size()) > o.limit) files.resize(static_cast<std::size_t>(o.limit));

  std::vector<Row> rows;
  const auto start = std::chrono::steady_clock::now();
  bench::LoopPerception perception;  // kept from one silhouette to the next, as a task's components are
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::vector<Row> image_rows = run_image(files[i], o, *read.model, perception);
    rows.insert(rows.end(), image_rows.begin(), image_rows.end());
    if ((i + 1) % 50 == 0 || i + 1 == files.size())
      std::fprintf(stderr, "[%zu/%zu] %.0f s\n", i + 1, files.size(),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  write_csv(o.out, rows);
  print_summary(rows, static_cast<int>(files.size()));
  std::printf("rows: %s\n", o.out.c_str());
  return 0;
}
