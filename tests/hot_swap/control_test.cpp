// The control channel: a Unix-domain socket of mode 0600 in a folder closed to others, one
// request per connection; and `agarre run --control` driven by `agarre ctl` end to end, with the
// swaps in the run report.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "agarre/host/control_channel.hpp"
#include "hot_swap_support.hpp"

extern char** environ;

namespace {
namespace fs = std::filesystem;
using namespace agarre;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

// A folder closed to others (scratch folders follow the umask, which may open them to the group).
fs::path private_folder(const std::string& name) {
  const fs::path dir = agarre::test::scratch_dir(name);
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::replace);
  return dir;
}

struct Command {
  int exit_code = -1;
  std::string output;  // standard output and error
};

// Runs `agarre ARGS...` to its end.
Command run_cli(const std::string& args) {
  Command c;
  FILE* pipe = ::popen((std::string("'") + AGARRE_CLI + "' " + args + " 2>&1").c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) c.output += buffer.data();
  const int status = ::pclose(pipe);
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

// `agarre run ...` in the background, its output into a file; killed if the test ends first.
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& log) {
    std::vector<std::string> argv_text{AGARRE_CLI};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    const int spawned = ::posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) pid_ = -1;
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  bool running() const { return pid_ > 0; }
  // The exit code once it has ended within `timeout`; -1 otherwise.
  int wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
};

std::string file_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("control server: mode 0600, the handler's reply, one request per connection", "[control]") {
  const fs::path dir = private_folder("hot_swap_control");
  const fs::path socket = dir / "run.sock";
  ControlServer server;
  std::vector<std::string> seen;
  REQUIRE_FALSE(server.start(socket, [&](const std::string& request) {
    seen.push_back(request);
    return "ok: got '" + request + "'";
  }));
  CHECK(server.path() == socket);
  struct ::stat st {};
  REQUIRE(::lstat(socket.c_str(), &st) == 0);
  CHECK(S_ISSOCK(st.st_mode));
  CHECK((st.st_mode & 0777) == 0600);

  std::string error;
  CHECK(control_request(socket, "set filter alpha 0.3", error) == std::optional<std::string>("ok: got 'set filter alpha 0.3'"));
  CHECK(control_request(socket, "status", error) == std::optional<std::string>("ok: got 'status'"));
  CHECK(error.empty());

  // A second server on a live socket is refused; the first one serves on.
  ControlServer second;
  const auto refused = second.start(socket, [](const std::string&) { return std::string("ok: second"); });
  REQUIRE(refused);
  CHECK(*refused == "another run is serving on '" + socket.string() + "'");
  CHECK(control_request(socket, "again", error) == std::optional<std::string>("ok: got 'again'"));

  server.stop();
  CHECK(seen.size() == 4);  // the second server's probe ("status") included
  CHECK_FALSE(fs::exists(socket));  // removed on stop
}

TEST_CASE("control server: a folder other users may write is refused", "[control]") {
  const fs::path open = agarre::test::scratch_dir("hot_swap_control_open");
  fs::permissions(open, fs::perms::all, fs::perm_options::replace);  // 0777, not sticky
  ControlServer server;
  const auto why = server.start(open / "run.sock", [](const std::string&) { return std::string("ok: no"); });
  REQUIRE(why);
  CHECK(*why == "the control folder '" + open.string() + "' is writable by other users");
  CHECK_FALSE(fs::exists(open / "run.sock"));

  // Sticky (as /tmp): others may write but not remove or rename what is ours.
  fs::permissions(open, fs::perms::all | fs::perms::sticky_bit, fs::perm_options::replace);
  CHECK_FALSE(server.start(open / "run.sock", [](const std::string&) { return std::string("ok: yes"); }));
  server.stop();

  // A missing folder is made, closed to others.
  const fs::path made = private_folder("hot_swap_control_made") / "sockets";
  ControlServer third;
  REQUIRE_FALSE(third.start(made / "run.sock", [](const std::string&) { return std::string("ok"); }));
  CHECK(fs::status(made).permissions() == fs::perms::owner_all);
}

TEST_CASE("control request: no socket, an error naming the path", "[control]") {
  const fs::path missing = private_folder("hot_swap_control_missing") / "nobody.sock";
  std::string error;
  CHECK_FALSE(control_request(missing, "status", error));
  CHECK_THAT(error, StartsWith("cannot connect to '" + missing.string() + "': "));
  CHECK_THAT(error, Contains("is the task running with --control?"));

  const Command ctl = run_cli("ctl --socket '" + missing.string() + "' status");
  CHECK(ctl.exit_code == 1);
  CHECK_THAT(ctl.output, Contains(missing.string()));
}

TEST_CASE("agarre run --control, driven by agarre ctl: replies, exit codes, the swaps in the report", "[control][cli]") {
  const fs::path dir = private_folder("hot_swap_cli");
  const fs::path task = dir / "task.xml";
  const fs::path socket = dir / "run.sock";
  const fs::path report = dir / "report.json";
  // 25 Hz, long enough never to end on its own within the test (stopped through the socket).
  agarre::test::write_file(task.string(), R"(<?xml version="1.0"?>
<task name="cli_swap">
  <clock mode="wall" period="0.04"/>
  <run cycles="3000"/>
  <component id="source" type="demo.ramp"/>
  <component id="gain" type="demo.gain"/>
  <connect from="source.value" to="gain.in"/>
</task>
)");
  Child run({"run", task.string(), "--control", socket.string(), "--report", report.string(), "-q"}, dir / "run.log");
  REQUIRE(run.running());
  std::string error;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!control_request(socket, "status", error, 1.0) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  INFO(file_text(dir / "run.log"));
  REQUIRE(fs::exists(socket));
  struct ::stat st {};
  REQUIRE(::lstat(socket.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);

  const std::string ctl = "ctl --socket '" + socket.string() + "' ";
  const Command set = run_cli(ctl + "set gain gain 2.5");
  CHECK(set.exit_code == 0);
  CHECK(set.output == "ok: gain.gain = 2.5\n");
  const Command bad = run_cli(ctl + "swap gain demo.image_source");
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.output, StartsWith("error: 'gain' keeps running as demo.gain: the replacement's interfaces differ"));
  const Command status = run_cli(ctl + "status");
  CHECK(status.exit_code == 0);
  CHECK_THAT(status.output, Contains("gain=demo.gain (agarre_demo.so)"));
  const Command stop = run_cli(ctl + "stop");
  CHECK(stop.exit_code == 0);
  CHECK(stop.output == "ok: the task stops after this cycle\n");

  REQUIRE(run.wait(std::chrono::seconds(10)) == 0);
  CHECK_FALSE(fs::exists(socket));  // removed when the run ends
  const auto j = nlohmann::json::parse(file_text(report));
  REQUIRE(j.contains("swaps"));
  const auto& swaps = j["swaps"];
  REQUIRE(swaps.size() == 3);  // status is a query, not logged
  CHECK(swaps[0]["request"] == "set gain gain 2.5");
  CHECK(swaps[0]["ok"] == true);
  CHECK(swaps[0]["source"] == "control");
  CHECK(swaps[0]["result"] == "ok: gain.gain = 2.5");
  CHECK(swaps[0]["cycle"].get<std::uint64_t>() > 0);
  CHECK(swaps[0]["latency_s"].get<double>() >= 0.0);
  CHECK(swaps[0]["latency_s"].get<double>() < 2.0);  // applied at the next cycle boundary (40 ms), generously
  CHECK(swaps[0]["task_time_s"].get<double>() == Approx(swaps[0]["cycle"].get<double>() * 0.04));
  CHECK(swaps[1]["ok"] == false);
  CHECK(swaps[1]["cycle"].get<std::uint64_t>() >= swaps[0]["cycle"].get<std::uint64_t>());
  CHECK(swaps[2]["request"] == "stop");
  CHECK(j["stop_reason"] == "stop requested on the control channel");
}

TEST_CASE("agarre run --watch: a rebuilt plugin with a changed behaviour is picked up without a command", "[control][cli][watch]") {
  const fs::path dir = private_folder("hot_swap_cli_watch");
  const fs::path library = dir / "plugins" / "swap_fixture.so";
  fs::create_directories(library.parent_path());
  agarre::hot_swap_test::install_variant(1, library);
  const fs::path task = dir / "task.xml", socket = dir / "run.sock", report = dir / "report.json";
  // The monitor ends the run once the value is 2: only build 2 of the fixture writes that.
  agarre::test::write_file(task.string(), R"(<?xml version="1.0"?>
<task name="cli_watch">
  <plugins path="plugins"/>
  <clock mode="wall" period="0.02"/>
  <run cycles="1000"/>
  <component id="source" type="swapfix.constant"/>
  <component id="monitor" type="demo.monitor">
    <param name="target" value="2"/>
    <param name="done_after" value="1"/>
  </component>
  <connect from="source.value" to="monitor.value"/>
</task>
)");
  Child run({"run", task.string(), "--watch", "--watch-period", "0.05", "--control", socket.string(), "--report",
             report.string(), "-q"},
            dir / "run.log");
  REQUIRE(run.running());
  // The control socket is served once the watch has taken the files' state: rebuild after it.
  std::string error;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!control_request(socket, "status", error, 1.0) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  REQUIRE(fs::exists(socket));
  agarre::hot_swap_test::install_variant(2, library);

  const int code = run.wait(std::chrono::seconds(15));
  INFO(file_text(dir / "run.log"));
  REQUIRE(code == 0);
  const auto j = nlohmann::json::parse(file_text(report));
  CHECK(j["stop_reason"] == "done signal from monitor");
  CHECK(j["cycles"].get<std::uint64_t>() < 1000);
  REQUIRE(j["swaps"].size() == 1);
  CHECK(j["swaps"][0]["source"] == "watch");
  CHECK(j["swaps"][0]["request"] == "reload " + fs::weakly_canonical(library).string());
  CHECK(j["swaps"][0]["ok"] == true);
}
