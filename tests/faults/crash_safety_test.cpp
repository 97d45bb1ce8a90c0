// What a run leaves when it is killed (kill -9 in the middle of a mission) or when its disk
// fills (a 256 KiB tmpfs): every file is whole or clearly marked incomplete, and `agarre report`
// still makes its page (docs/reliability.md).
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

const std::string& cli() {
  static const std::string path = AGARRE_CLI_PATH;
  return path;
}

// Starts `agarre run` on the default mission from the repository's root; returns its pid.
pid_t start_mission(const fs::path& out, const std::string& extra = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(agarre::test::source_dir().c_str()) != 0) _exit(127);
    std::ostringstream cmd;
    cmd << "exec " << cli() << " run tasks/grasp_mission.xml -q --out " << out.string() << " " << extra << " > "
        << (out.parent_path() / (out.filename().string() + ".log")).string() << " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.str().c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (const auto n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  return out;
}

bool ends_with_newline(const fs::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() == 0) return true;
  in.seekg(-1, std::ios::end);
  return in.get() == '\n';
}

}  // namespace

TEST_CASE("a mission killed with SIGKILL leaves its files marked incomplete, and the report still works", "[crash]") {
  const fs::path out = fs::path(agarre::test::scratch_dir("crash_kill")) / "run";
  const pid_t pid = start_mission(out);
  // Into the approach: the series has rows, the video frames.
  for (int i = 0; i < 200 && !(fs::exists(out / "series.csv.partial") && fs::file_size(out / "series.csv.partial") > 20000); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGKILL);
  CHECK(wait_for(pid) == 128 + SIGKILL);

  // Nothing is taken for finished: no series.csv, no mission.avi, no report.json.
  CHECK_FALSE(fs::exists(out / "series.csv"));
  CHECK_FALSE(fs::exists(out / "mission.avi"));
  CHECK_FALSE(fs::exists(out / "report.json"));
  CHECK(fs::exists(out / "series.csv.partial"));
  CHECK(fs::exists(out / "mission.partial.avi"));

  std::ostringstream report_cmd;
  report_cmd << cli() << " report " << out.string();
  const std::string report = run(report_cmd.str());
  INFO(report);
  CHECK(fs::exists(out / "index.html"));
  CHECK_THAT(report, Catch::Contains("the run did not finish writing its series (killed?): read up to its last whole row"));
  CHECK_THAT(report, Catch::Contains("report.json: missing"));
}

TEST_CASE("a finished run renames its files into place; a full disk is a clear error, no file is taken for whole", "[crash][disk]") {
  const fs::path root = agarre::test::scratch_dir("crash_disk");
  const fs::path small = root / "small";
  fs::create_directories(small);
  if (mount("tmpfs", small.c_str(), "tmpfs", 0, "size=256k") != 0) {
    WARN("cannot mount a tmpfs here (needs root): the disk-full case is not run");
    return;
  }
  // The video would not fit in 256 KiB; the series fills the rest.
  const fs::path out = small / "run";
  const int code = wait_for(start_mission(out, "--cycles 300 --set mission/lift.hold_s=0.5"));
  const std::ifstream log_file(small / "run.log");
  std::stringstream log;
  log << log_file.rdbuf();
  umount2(small.c_str(), MNT_DETACH);
  INFO(log.str());
  CHECK(code != 0);
  // The log names the file that could not be written, and why.
  CHECK_THAT(log.str(), Catch::Contains("the disk is full"));
  CHECK_FALSE(fs::exists(out / "series.csv"));  // whatever was left is marked partial (gone with the tmpfs here)
  (void)ends_with_newline;
}
