#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#ifdef AGARRE_TEST_KEEP_VIDEOIO
#include <opencv2/videoio/registry.hpp>

namespace {
// A reference to videoio, so that the linker keeps it among the executable's libraries (see
// tests/CMakeLists.txt) and it stays loaded after the plugins are unloaded.
[[maybe_unused]] const bool videoio_kept_loaded = !cv::videoio_registry::getBackends().empty();
}  // namespace
#endif

namespace agarre::test {
namespace fs = std::filesystem;

std::string plugin_dir() { return AGARRE_TEST_PLUGIN_DIR; }
std::string source_dir() { return AGARRE_SOURCE_DIR; }
std::string test_binary_dir() { return AGARRE_TEST_BINARY_DIR; }

std::string scratch_dir(const std::string& name) {
  const fs::path p = fs::path(test_binary_dir()) / "scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

Loaded load_text(const std::string& xml, const std::string& path, const std::vector<ParamOverride>& overrides) {
  Loaded l;
  l.host = std::make_unique<PluginHost>();
  l.host->add_search_path(plugin_dir());
  TaskDef def = load_task_text(xml, path, l.diags);
  for (const auto& p : def.plugin_paths) l.host->add_search_path(p);
  l.host->discover(l.diags);
  l.task = Task::build(def, *l.host, overrides, l.diags);
  return l;
}

double double_parameter(const Loaded& l, const std::string& path, const std::string& name) {
  REQUIRE(l.task);
  const auto i = l.task->find(path);
  REQUIRE(i < l.task->nodes().size());
  return std::get<double>(l.task->nodes()[i].component->parameter(name));
}

Loaded load_file(const std::string& path, const std::vector<ParamOverride>& overrides) {
  Loaded l;
  l.host = std::make_unique<PluginHost>();
  l.host->add_search_path(plugin_dir());
  l.task = Task::from_file(path, *l.host, overrides, l.diags);
  return l;
}

RunResult run_source_task(const std::string& file, const std::vector<ParamOverride>& overrides,
                          std::optional<std::uint64_t> cycles) {
  auto loaded = load_file(source_dir() + "/tasks/" + file, overrides);
  INFO(loaded.errors());
  REQUIRE(loaded.task);
  if (cycles) loaded.task->settings().cycles = cycles;
  Executor ex(*loaded.task);
  return ex.run();
}

std::size_t index_entries(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] != '#';
  return n;
}

std::string write_file(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace agarre::test
