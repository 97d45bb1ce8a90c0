// `agarre run --out DIR` (framework/cli/run_output.hpp): ${out} in a parameter value becomes DIR,
// the report goes to DIR/report.json, and --set still wins over the substituted value.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& args, std::string& output) {
  std::ostringstream line_text;
  line_text << AGARRE_CLI_PATH << " --plugin-path " << agarre::test::plugin_dir() << " run " << agarre::test::source_dir()
            << "/tests/mission_report/data/out_task.xml " << args << " 2>&1";
  const std::string line = line_text.str();
  FILE* pipe = ::popen(line.c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("run with --out puts the out-variable files and the report in the folder") {
  const fs::path dir = fs::path(agarre::test::test_binary_dir()) / "mission_report_runs" / "out_option";
  fs::remove_all(dir);
  std::string output;
  REQUIRE(run("--out " + dir.string(), output) == 0);
  CHECK(fs::is_regular_file(dir / "ramp.agrec"));
  CHECK(fs::is_regular_file(dir / "report.json"));
  CHECK(output.find("output folder (${out} in 1 parameter(s)): " + dir.string()) != std::string::npos);
}

TEST_CASE("an explicit --set wins over the out variable") {
  const fs::path dir = fs::path(agarre::test::test_binary_dir()) / "mission_report_runs" / "out_option_set";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string output;
  REQUIRE(run("--out " + dir.string() + " --set rec.file=" + (dir / "other.agrec").string(), output) == 0);
  CHECK(fs::is_regular_file(dir / "other.agrec"));
  CHECK_FALSE(fs::exists(dir / "ramp.agrec"));
}
