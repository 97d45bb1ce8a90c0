// The `agarre` command line: subcommands, messages and exit codes (docs/cli.md).
#include <unistd.h>

#include <catch2/catch.hpp>

#include <array>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "test_support.hpp"

using namespace agarre::test;

namespace {
struct Result {
  int code = -1;
  std::string output;  // stdout and stderr together
};

// `prefix` goes before the command (e.g. a setpriv that runs it as another user).
Result agarre_cli(const std::string& args, const std::string& prefix = "") {
  const std::string cmd = std::string("AGARRE_PLUGIN_PATH= ") + prefix + " '" + AGARRE_CLI_PATH + "' " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), p)) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}
}  // namespace

TEST_CASE("agarre validate accepts the demo task and exits 0", "[cli]") {
  const auto r = agarre_cli("validate " + source_dir() + "/tasks/demo.xml");
  INFO(r.output);
  CHECK(r.code == 0);
  CHECK_THAT(r.output, Catch::Contains("valid (13 components, 11 connections"));
}

TEST_CASE("agarre validate writes nothing: no output folder is made, no file is probed", "[cli]") {
  const auto dir = scratch_dir("cli_validate_writes");
  const auto task = write_file(dir + "/writer.xml", R"(<task name="writer">
  <component id="camera" type="demo.image_source"/>
  <component id="frames" type="vision.frame_writer">
    <param name="folder" value="${out}/frames"/>
    <param name="video" value="${out}/video/run.avi"/>
    <param name="window" value="off"/>
  </component>
  <connect from="camera.image" to="frames.image"/>
</task>)");
  const auto r = agarre_cli("validate " + task + " --set frames.folder=" + dir + "/made/frames --set frames.video=" + dir + "/video/run.avi");
  INFO(r.output);
  if (r.output.find("unknown component type 'vision.frame_writer'") != std::string::npos) return;  // a build without vision
  CHECK(r.code == 0);
  CHECK_FALSE(std::filesystem::exists(dir + "/made"));
  CHECK_FALSE(std::filesystem::exists(dir + "/video"));
}

TEST_CASE("a task name cannot hide a path: it names the output folder", "[cli]") {
  const auto dir = scratch_dir("cli_task_name");
  const auto task = write_file(dir + "/escape.xml", R"(<task name="../../../../tmp/x"><component id="src" type="demo.ramp"/></task>)");
  const auto r = agarre_cli("validate " + task);
  INFO(r.output);
  CHECK(r.code == 3);
  CHECK_THAT(r.output, Catch::Contains(task + ":1: error: invalid task name '../../../../tmp/x': it names the output folder out/<name>"));
}

TEST_CASE("agarre validate reports every error with file:line and exits 3", "[cli]") {
  const auto dir = scratch_dir("cli_invalid");
  const auto task = write_file(dir + "/bad.xml", R"(<task name="bad">
  <component id="src" type="demo.rampp"/>
  <component id="g" type="demo.gain"><param name="gian" value="2"/></component>
  <connect from="src.value" to="g.in"/>
</task>)");
  const auto r = agarre_cli("validate " + task);
  INFO(r.output);
  CHECK(r.code == 3);
  CHECK_THAT(r.output, Catch::Contains(task + ":2: error: unknown component type 'demo.rampp' for component 'src' (did you mean 'demo.ramp'?)"));
  CHECK_THAT(r.output, Catch::Contains(task + ":3: error: unknown parameter 'gian' for component 'g' (demo.gain) (did you mean 'gain'?)"));
  CHECK_THAT(r.output, Catch::Contains("2 error(s); the task was not run"));
}

TEST_CASE("agarre run runs a task, overrides parameters and writes a report", "[cli]") {
  const auto dir = scratch_dir("cli_run");
  const auto r = agarre_cli("run -q " + source_dir() + "/tasks/demo.xml --cycles 30 --clock free --set console.every=10 --report " +
                            dir + "/report.json");
  INFO(r.output);
  CHECK(r.code == 0);
  CHECK_THAT(r.output, Catch::Contains("cycle     20"));
  CHECK_THAT(r.output, Catch::Contains("stopped after 30 cycles (cycles)"));
  std::ifstream in(dir + "/report.json");
  const auto j = nlohmann::json::parse(in);
  CHECK(j["cycles"] == 30);
  CHECK(j["stop_reason"] == "cycles");
  CHECK(j["task"] == "demo");
}

TEST_CASE("bad option values are told in words: what was expected and what was given", "[cli]") {
  const std::string demo = source_dir() + "/tasks/demo.xml";
  const auto minus = agarre_cli("run -q " + demo + " --cycles -1");
  CHECK(minus.code == 2);
  CHECK_THAT(minus.output, Catch::Contains("expects a whole number of cycles, 0 or more, not '-1'"));
  CHECK(minus.output.size() < 300);  // not the type's whole range
  CHECK_THAT(agarre_cli("run -q " + demo + " --cycles 1e3").output, Catch::Contains("not '1e3'"));
  const auto nan = agarre_cli("run -q " + demo + " --watch --watch-period nan");
  CHECK(nan.code == 2);
  CHECK_THAT(nan.output, Catch::Contains("expects seconds between 0.01 and 60, not 'nan'"));
  const auto index = agarre_cli("run -q " + demo + " --cycles 2 --show damping.out[1]");
  CHECK(index.code == 2);
  CHECK_THAT(index.output, Catch::Contains("--show 'damping.out[1]': an index needs a list output, and 'damping.out' is a double"));
}

TEST_CASE("<executor realtime_priority>: the loop under SCHED_FIFO when allowed, else a warning and the normal scheduler", "[cli]") {
  // In /tmp, readable by every user: the second half runs as another one.
  const std::string task = "/tmp/agarre_realtime_" + std::to_string(::getpid()) + ".xml";
  std::ofstream(task) << R"(<task name="rt"><clock mode="wall" period="0.02"/><run cycles="5"/>
    <executor realtime_priority="30" threads="2"/>
    <component id="a" type="demo.ramp"/><component id="b" type="demo.ramp"/></task>)";
  std::filesystem::permissions(task, std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                                         std::filesystem::perms::others_read);
  const auto r = agarre_cli("run " + task);
  INFO(r.output);
  CHECK(r.code == 0);
  CHECK_THAT(r.output, Catch::Contains("stopped after 5 cycles"));
  // Another user can run the build's agarre only if every folder above it lets others in.
  bool others_can_run = true;
  for (std::filesystem::path p = AGARRE_CLI_PATH; p.has_relative_path(); p = p.parent_path())
    if ((std::filesystem::status(p).permissions() & std::filesystem::perms::others_exec) == std::filesystem::perms::none)
      others_can_run = false;
  if (::geteuid() == 0) {
    CHECK_THAT(r.output, Catch::Contains("running under SCHED_FIFO, priority 30"));
  } else {
    CHECK_THAT(r.output, Catch::Contains("SCHED_FIFO") || Catch::Contains("not applied"));
  }
  if (::geteuid() == 0 && others_can_run) {
    const auto nobody = agarre_cli("run " + task, "setpriv --reuid=65534 --regid=65534 --clear-groups");
    INFO(nobody.output);
    CHECK(nobody.code == 0);
    CHECK_THAT(nobody.output, Catch::Contains("<executor realtime_priority=\"30\"> not applied (Operation not permitted: needs root"));
    CHECK_THAT(nobody.output, Catch::Contains("stopped after 5 cycles"));
  }
  std::filesystem::remove(task);
}

TEST_CASE("agarre NAME runs agarre-NAME from beside it or from PATH, and lists those beside it", "[cli]") {
  const std::string dir = scratch_dir("cli_external");
  std::ofstream(dir + "/agarre-hello") << "#!/bin/sh\necho \"hello from agarre-hello: $*\"\n";
  std::filesystem::permissions(dir + "/agarre-hello", std::filesystem::perms::owner_all);
  const auto from_path = agarre_cli("hello a 'b c'", "PATH=" + dir + ":$PATH");
  CHECK(from_path.code == 0);
  CHECK(from_path.output == "hello from agarre-hello: a b c\n");
  const auto unknown = agarre_cli("no-such-command-xyz");
  CHECK(unknown.code == 2);
  CHECK_THAT(unknown.output, Catch::Contains("agarre: 'no-such-command-xyz' is not a command, and no 'agarre-no-such-command-xyz' is beside agarre"));
  // The build's own agarre-report is beside agarre (when the mission package is built): listed,
  // and run by `agarre report`.
  if (std::filesystem::exists(std::filesystem::path(AGARRE_CLI_PATH).parent_path() / "agarre-report")) {
    CHECK_THAT(agarre_cli("--help").output, Catch::Contains("runs agarre-report"));
    CHECK_THAT(agarre_cli("report --help").output, Catch::Contains("agarre report (agarre-report): plots and an HTML page"));
  }
}

TEST_CASE("usage errors exit 2, unknown types for describe exit 4", "[cli]") {
  CHECK(agarre_cli("").code == 2);
  CHECK(agarre_cli("frobnicate").code == 2);
  CHECK(agarre_cli("run").code == 2);
  CHECK(agarre_cli("run " + source_dir() + "/tasks/demo.xml --set nodot").code == 2);
  const auto r = agarre_cli("describe demo.gian");
  CHECK(r.code == 4);
  CHECK_THAT(r.output, Catch::Contains("unknown component type 'demo.gian' (did you mean 'demo.gain'?)"));
}

TEST_CASE("plugins, describe and schema list what the plugins declare", "[cli]") {
  const auto list = agarre_cli("plugins");
  CHECK(list.code == 0);
  CHECK_THAT(list.output, Catch::Contains("demo.lowpass"));
  CHECK_THAT(list.output, Catch::Contains("core.replay"));
  const auto d = agarre_cli("describe demo.lowpass");
  CHECK(d.code == 0);
  CHECK_THAT(d.output, Catch::Contains("alpha : double = 0.5  [0, 1]"));
  CHECK_THAT(d.output, Catch::Contains("in -->|"));
  const auto b = agarre_cli("describe " + source_dir() + "/behaviors/smooth_and_scale.xml");
  CHECK(b.code == 0);
  CHECK_THAT(b.output, Catch::Contains("alpha = 0.2 -> smooth.alpha"));
  const auto x = agarre_cli("schema");
  CHECK(x.code == 0);
  CHECK_THAT(x.output, Catch::Contains("<xs:enumeration value=\"demo.gain\">"));
}

TEST_CASE("docs/plugin-reference.md is the output of describe --markdown", "[cli][docs]") {
  const auto r = agarre_cli("describe --markdown");
  REQUIRE(r.code == 0);
  std::ifstream in(source_dir() + "/docs/plugin-reference.md");
  const std::string committed((std::istreambuf_iterator<char>(in)), {});
  INFO("regenerate with: agarre describe --markdown -o docs/plugin-reference.md");
  CHECK(committed == r.output);
}

TEST_CASE("the generated XSD validates every task and behavior file of the tree", "[cli][schema]") {
  const auto dir = scratch_dir("cli_schema");
  REQUIRE(agarre_cli("schema -o " + dir + "/agarre.xsd").code == 0);
  for (const char* folder : {"tasks", "behaviors"}) {
    for (const auto& e : std::filesystem::directory_iterator(source_dir() + "/" + folder)) {
      if (e.path().extension() != ".xml") continue;
      const std::string cmd = "xmllint --noout --schema " + dir + "/agarre.xsd " + e.path().string() + " 2>&1";
      INFO(cmd);
      CHECK(std::system(cmd.c_str()) == 0);
    }
  }
  // and it rejects a misspelt element, so an editor flags it
  const auto bad = write_file(dir + "/bad.xml", "<task><componnt id=\"a\" type=\"demo.gain\"/></task>");
  CHECK(std::system(("xmllint --noout --schema " + dir + "/agarre.xsd " + bad + " > /dev/null 2>&1").c_str()) != 0);
}
