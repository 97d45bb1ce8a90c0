// Every task and behavior file of the tree loads and validates against the real plugins, not
// only against the XSD: `agarre validate` on each, run from the repository root as the docs run
// them. A behavior file validates on its own, its exported inputs left open. The two tasks that
// play a recorded stereo sequence are given one made here by tasks/make_stereo_sequence.xml.
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string output;
};

Result agarre_in_source_dir(const std::string& args) {
  const std::string cmd = "cd '" + agarre::test::source_dir() + "' && '" + AGARRE_CLI_PATH + "' " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  char buf[4096];
  while (const auto n = fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// tasks/*.xml, behaviors/*.xml and every plugin's behaviors/*.xml, relative to the source tree.
std::vector<std::string> task_and_behavior_files() {
  const fs::path root = agarre::test::source_dir();
  std::vector<std::string> out;
  const auto add_folder = [&](const fs::path& folder) {
    for (const auto& e : fs::directory_iterator(folder))
      if (e.is_regular_file() && e.path().extension() == ".xml") out.push_back(fs::relative(e.path(), root).string());
  };
  add_folder(root / "tasks");
  add_folder(root / "behaviors");
  for (const auto& e : fs::recursive_directory_iterator(root / "plugins"))
    if (e.is_directory() && e.path().filename() == "behaviors") add_folder(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("every task and behavior file of the tree validates against the plugins", "[tasks]") {
  const fs::path sequence = fs::temp_directory_path() / "agarre_task_files_sequence";
  fs::remove_all(sequence);
  const Result made = agarre_in_source_dir("run tasks/make_stereo_sequence.xml --cycles 2 --quiet --set left_files.folder=" +
                                           (sequence / "left").string() + " --set left_files.video=" + (sequence / "left.avi").string() +
                                           " --set right_files.folder=" + (sequence / "right").string());
  INFO(made.output);
  REQUIRE(made.code == 0);
  const std::string played = " --set camera.left=" + (sequence / "left").string() + " --set camera.right=" + (sequence / "right").string();
  const std::map<std::string, std::string> extra{{"tasks/grasp_tracking_sequence.xml", played},
                                                 {"tasks/perception_stereo_sequence.xml", played}};

  const auto files = task_and_behavior_files();
  CHECK(files.size() >= 17);  // 12 tasks, 5 behaviors, 1 plugin behavior when this was written
  for (const auto& file : files) {
    DYNAMIC_SECTION(file) {
      const auto it = extra.find(file);
      const Result r = agarre_in_source_dir("validate " + file + (it == extra.end() ? "" : it->second));
      INFO(r.output);
      CHECK(r.code == 0);
      CHECK(r.output.find(file + ": valid (") != std::string::npos);
    }
  }
}
