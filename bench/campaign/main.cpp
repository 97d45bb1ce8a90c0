// agarre-campaign: the grasp campaign of issue 8. Runs many grasp missions (objects x poses x
// perturbation draws x methods) as child processes of `agarre run`, in parallel and shardable,
// and reports the success rate with a 95 % Wilson interval per object and overall, the failure
// reasons and the time per mission, the thesis's grasp beside the two baselines (naive and
// antipodal, plugins/mission/baselines) run on the same scenes and seeds. docs: see
// docs/campaign.md.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include "agarre/campaign/campaign_figure.hpp"
#include "agarre/campaign/mission_record.hpp"
#include "agarre/campaign/plan.hpp"
#include "agarre/campaign/results.hpp"
#include "agarre/campaign/runner.hpp"
#include "agarre/campaign/scene_writer.hpp"
#include "agarre/campaign/silhouette_objects.hpp"
#include "agarre/text/atomic_write.hpp"

namespace fs = std::filesystem;
namespace text = agarre::text;
using namespace agarre::campaign;

namespace {

// Replaces `file` with `content` (whole or not at all); says why not on stderr.
bool write_whole(const fs::path& file, const std::string& content) {
  const text::FileWrite written = text::write_file_atomically(file, content);
  if (!written.ok) std::cerr << "agarre-campaign: " << written.error << "\n";
  return written.ok;
}

struct Options {
  std::string repo = ".";
  std::string objects = "all";
  std::string objects_dir = "sim/objects";
  std::string silhouettes;  // a folder of images, made into objects in <out>/objects
  int poses = 1;
  int variants = 1;
  std::string perturb = "all";
  std::string methods = "thesis,naive,antipodal";
  std::string robot = "arm";  // issue 24: the arm by default, the floating gripper beside it
  std::string task_thesis;
  std::string task_baseline;
  std::string agarre;
  std::vector<std::string> plugin_paths;
  std::string out = "out/campaign";
  int jobs = 0;
  std::string shard = "1/1";
  double timeout_s = 300.0;
  std::uint64_t seed = 1;
  bool video = false;
  bool dry_run = false;
  bool collect = false;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string w;
  while (std::getline(s, w, ','))
    if (!w.empty()) out.push_back(w);
  return out;
}

std::vector<std::string> library_objects(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".xml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

// The files of one mission: <out>/missions/<scene id>/{scene.xml, calibration.xml, <method>.*}.
struct MissionFiles {
  fs::path dir, scene, calibration, report, log, series, video, job;
};

MissionFiles files_of(const fs::path& out, const Mission& m) {
  MissionFiles f;
  f.dir = out / "missions" / m.scene_id();
  f.scene = f.dir / "scene.xml";
  f.calibration = f.dir / "calibration.xml";
  f.report = f.dir / (m.method + ".json");
  f.log = f.dir / (m.method + ".log");
  f.series = f.dir / (m.method + "_series.csv");
  f.video = f.dir / (m.method + ".avi");
  f.job = f.dir / (m.method + "_job.json");  // the campaign's record of the process (mission_record.hpp)
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"agarre-campaign: many grasp missions, the thesis's grasp against two baselines (issue 8)"};
  Options o;
  app.add_option("--repo", o.repo, "The agarre repository (tasks, behaviors, objects are found from it)")->capture_default_str();
  app.add_option("--objects", o.objects, "Comma-separated object names of the library, or 'all'")->capture_default_str();
  app.add_option("--objects-dir", o.objects_dir, "The object library, relative to --repo")->capture_default_str();
  app.add_option("--silhouettes", o.silhouettes,
                 "A folder of binary silhouette images: each becomes an object (10 cm longest side, docs/campaign.md) in "
                 "<out>/objects, used as --objects-dir");
  app.add_option("--poses", o.poses, "Poses per object (placements drawn from the seed)")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--variants", o.variants, "Perturbation draws per pose")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--perturb", o.perturb, "all, none or a list of calibration,lighting,pose,friction,distractors")->capture_default_str();
  app.add_option("--methods", o.methods, "Comma-separated: thesis, naive, antipodal")->capture_default_str();
  app.add_option("--robot", o.robot,
                 "arm or floating: the robot of every mission's scene (every method; the tasks differ only in their own scene)")
      ->check(CLI::IsMember({"floating", "arm"}))
      ->capture_default_str();
  app.add_option("--task", o.task_thesis, "Task of the thesis method (default: tasks/grasp_mission.xml, or grasp_mission_floating.xml floating)");
  app.add_option("--baseline-task", o.task_baseline,
                 "Task of the baselines (default: tasks/grasp_mission_baseline_floating.xml, with the mission's scene: the arm too)");
  app.add_option("--agarre", o.agarre, "The agarre executable (default: the one beside this program)");
  app.add_option("--plugin-path", o.plugin_paths, "Extra plugin folder for agarre (repeatable)");
  app.add_option("--out", o.out, "Output folder")->capture_default_str();
  app.add_option("--jobs,-j", o.jobs, "Missions at once (0: the machine's cores)")->check(CLI::Range(0, 256))->capture_default_str();
  app.add_option("--shard", o.shard, "Run shard i of n (i/n): scenes dealt round-robin")->capture_default_str();
  app.add_option("--timeout", o.timeout_s, "Wall-clock limit per mission, s")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_option("--seed", o.seed, "Campaign seed (poses, perturbations)")->capture_default_str();
  app.add_flag("--video", o.video, "Keep each mission's annotated video (otherwise one frame)");
  app.add_flag("--dry-run", o.dry_run, "List the missions and write their scene files, run nothing");
  app.add_flag("--collect", o.collect, "Run nothing: summarize the reports already in --out (e.g. after every shard ran)");
  CLI11_PARSE(app, argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines also when the output is a file

  std::string error;
  const auto perturbations = parse_perturbations(o.perturb, error);
  const auto shard = perturbations ? parse_shard(o.shard, error) : std::nullopt;
  if (!perturbations || !shard) {
    std::cerr << "agarre-campaign: " << error << "\n";
    return 2;
  }
  const fs::path repo = fs::weakly_canonical(fs::absolute(o.repo));
  if (!o.silhouettes.empty() && !o.collect) {
    try {
      const SilhouetteObjects made = write_silhouette_objects(o.silhouettes, fs::absolute(o.out) / "objects");
      std::printf("silhouettes: %zu objects in %s (%zu scaled down to fit the gripper), %zu refused\n",
                  made.objects.size(), (fs::absolute(o.out) / "objects").c_str(), made.scaled_down.size(),
                  made.rejected.size());
      for (const std::string& note : made.scaled_down) std::printf("  scaled %s\n", note.c_str());
      for (const std::string& why : made.rejected) std::printf("  refused %s\n", why.c_str());
    } catch (const std::exception& e) {
      std::cerr << "agarre-campaign: " << e.what() << "\n";
      return 2;
    }
  }
  if (!o.silhouettes.empty()) o.objects_dir = (fs::absolute(o.out) / "objects").string();
  const fs::path objects_dir = fs::weakly_canonical(repo / o.objects_dir);
  if (!fs::is_directory(objects_dir)) {
    std::cerr << "agarre-campaign: --objects-dir: no folder " << objects_dir << "\n";
    return 2;
  }
  CampaignSpec spec;
  spec.objects = o.objects == "all" ? library_objects(objects_dir) : split(o.objects);
  for (const std::string& name : spec.objects)
    if (!fs::exists(objects_dir / (name + ".xml"))) {
      std::cerr << "agarre-campaign: --objects: no object file " << (objects_dir / (name + ".xml")) << "\n";
      return 2;
    }
  spec.poses = o.poses;
  spec.variants = o.variants;
  spec.perturbations = *perturbations;
  spec.methods = split(o.methods);
  spec.seed = o.seed;
  for (const std::string& m : spec.methods)
    if (m != "thesis" && m != "naive" && m != "antipodal") {
      std::cerr << "agarre-campaign: --methods: unknown method '" << m << "' (thesis, naive, antipodal)\n";
      return 2;
    }
  const fs::path task_thesis = o.task_thesis.empty()
                                   ? repo / (o.robot == "arm" ? "tasks/grasp_mission.xml" : "tasks/grasp_mission_floating.xml")
                                   : fs::absolute(o.task_thesis);
  const fs::path task_baseline = o.task_baseline.empty() ? repo / "tasks/grasp_mission_baseline_floating.xml" : fs::absolute(o.task_baseline);
  const fs::path agarre = o.agarre.empty() ? self_dir() / "agarre" : fs::absolute(o.agarre);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = o.jobs > 0 ? o.jobs : cores;
  const fs::path out = fs::absolute(o.out);

  const std::vector<Mission> all = plan_missions(spec);
  const std::vector<Mission> missions = o.collect ? all : select_shard(all, *shard);
  std::printf("campaign: %zu objects x %d poses x %d variants x %zu methods = %zu missions; shard %d/%d: %zu; perturbations %s; %d job(s)\n",
              spec.objects.size(), spec.poses, spec.variants, spec.methods.size(), all.size(), shard->index, shard->count,
              missions.size(), to_string(spec.perturbations).c_str(), jobs);

  SceneSetup setup;
  setup.robot_mode = o.robot;
  setup.objects_dir = objects_dir.string();
  // The distractors are the library's, whatever folder the objects come from.
  setup.distractors_dir = fs::weakly_canonical(repo / "sim/objects").string();
  setup.render_threads = std::max(1, cores / jobs);
  std::vector<Job> list;
  std::vector<MissionFiles> files;
  for (const Mission& m : missions) {
    const MissionFiles f = files_of(out, m);
    files.push_back(f);
    if (o.collect) continue;
    fs::create_directories(f.dir);
    if (!write_whole(f.scene, scene_xml(m, spec.perturbations, setup)) ||
        (spec.perturbations.calibration && !write_whole(f.calibration, rough_calibration_xml(m))))
      return 1;
    Job job;
    job.argv.push_back(agarre.string());
    for (const std::string& p : o.plugin_paths) {
      job.argv.push_back("--plugin-path");
      job.argv.push_back(fs::absolute(p).string());
    }
    const bool thesis = m.method == "thesis";
    job.argv.insert(job.argv.end(), {"run", (thesis ? task_thesis : task_baseline).string(), "-q", "--report", f.report.string()});
    const auto set = [&job](const std::string& s) {
      job.argv.push_back("--set");
      job.argv.push_back(s);
    };
    set("sim.scene=" + f.scene.string());
    set("series.file=" + f.series.string());
    set("video.video=" + f.video.string());
    if (!o.video) set("video.every=1000000");
    if (!thesis) set("mission/approach.method=" + m.method);  // the baseline approach's (grasp_approach_baseline.xml)
    if (spec.perturbations.calibration) {
      set("mission/approach.calibration=" + f.calibration.string());
      set("mission/close.calibration=" + f.calibration.string());
    }
    job.log_file = f.log.string();
    job.timeout_s = o.timeout_s;
    if (o.dry_run) {
      std::printf("%4d %-40s seed %-10llu (%.3f, %.3f, %.2f rad)", m.index, m.id().c_str(), static_cast<unsigned long long>(m.seed),
                  m.placement.x_m, m.placement.y_m, m.placement.yaw_rad);
      if (m.friction) std::printf(" friction %.2f", *m.friction);
      std::printf("\n");
    }
    list.push_back(std::move(job));
  }
  if (o.dry_run) {
    if (!list.empty()) {
      std::printf("first command (run from %s):\n ", repo.c_str());
      for (const std::string& a : list.front().argv) std::printf(" %s", a.c_str());
      std::printf("\n");
    }
    return 0;
  }

  std::vector<MissionResult> results(missions.size());
  if (o.collect) {
    for (std::size_t k = 0; k < missions.size(); ++k) {
      const std::optional<JobOutcome> job = read_job_outcome(files[k].job);
      results[k] = mission_result(missions[k], files[k].report, files[k].log, job ? &*job : nullptr);
    }
  } else {
    // agarre run resolves the tasks' relative paths (landmark, scenes) from the repository root.
    fs::current_path(repo);
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t finished = 0;
    int succeeded = 0;
    run_jobs(list, jobs, [&](std::size_t k, const JobOutcome& outcome) {
      if (!write_job_outcome(files[k].job, outcome))
        std::cerr << "agarre-campaign: cannot write " << files[k].job << " (--collect will not know this mission's exit)\n";
      results[k] = mission_result(missions[k], files[k].report, files[k].log, &outcome);
      ++finished;
      if (results[k].outcome == "succeeded") ++succeeded;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("[%zu/%zu %.0f s] %-40s %-9s %5.1f s  %s  (%d succeeded so far)\n", finished, missions.size(), elapsed,
                  missions[k].id().c_str(), results[k].outcome.c_str(), results[k].wall_time_s,
                  results[k].outcome == "succeeded" ? "" : results[k].reason.c_str(), succeeded);
      std::fflush(stdout);
    });
  }
  // Missions skipped after an interruption have no result.
  std::erase_if(results, [](const MissionResult& r) { return r.outcome.empty(); });
  const Summary summary = summarize(results, spec.methods);
  fs::create_directories(out);
  const std::string stem = shard->count > 1 && !o.collect ? "results_shard" + std::to_string(shard->index) + "of" + std::to_string(shard->count) : "results";
  const std::string markdown = summary_markdown(summary, spec.methods);
  if (!write_whole(out / (stem + ".csv"), results_csv(results)) || !write_whole(out / (stem + ".json"), results_json(results, summary).dump(2)) ||
      !write_whole(out / (stem == "results" ? "summary.md" : stem + "_summary.md"), markdown))
    return 1;
  const fs::path figure = out / (stem + ".png");
  const std::string title = "Grasp campaign: " + std::to_string(results.size()) + " missions (" + o.robot + ", perturbations " + o.perturb + ")";
  if (!cv::imwrite(figure.string(), campaign_figure(title, summary, results, spec.methods))) {
    std::cerr << "agarre-campaign: cannot write the figure " << figure << "\n";
    return 1;
  }
  std::printf("\n%s\nresults: %s, figure: %s\n", markdown.c_str(), (out / (stem + ".csv")).c_str(), figure.c_str());
  return 0;
}
