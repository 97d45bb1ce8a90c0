#include "hot_swap_support.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <thread>

namespace agarre::hot_swap_test {
namespace fs = std::filesystem;

fs::path demo_library() { return fs::path(agarre::test::plugin_dir()) / "agarre_demo.so"; }

fs::path fixture_variant(int variant) {
  return fs::path(AGARRE_SWAP_FIXTURE_DIR) / ("v" + std::to_string(variant)) / "swap_fixture.so";
}

namespace {
fs::path temporary_beside(const fs::path& destination) {
  return destination.parent_path() / ("." + destination.filename().string() + ".writing");
}
}  // namespace

void install_variant(int variant, const fs::path& destination) {
  const fs::path temporary = temporary_beside(destination);
  fs::copy_file(fixture_variant(variant), temporary, fs::copy_options::overwrite_existing);
  fs::rename(temporary, destination);
}

void write_atomically(const fs::path& destination, const std::string& text) {
  const fs::path temporary = temporary_beside(destination);
  std::ofstream(temporary, std::ios::binary | std::ios::trunc) << text;
  fs::rename(temporary, destination);
}

Rig::Rig(const std::string& xml, RigOptions options) {
  host_ = std::make_unique<PluginHost>();
  for (const auto& p : options.search_paths) host_->add_search_path(p);
  host_->add_search_path(agarre::test::plugin_dir());
  Diagnostics diags;
  TaskDef def = xml.empty() ? load_task_file(options.task_file, diags) : load_task_text(xml, options.task_path, diags);
  for (const auto& p : def.plugin_paths) host_->add_search_path(p);
  if (options.discover) {
    host_->discover(diags);
  } else {
    if (options.libraries.empty()) options.libraries.push_back(demo_library());
    for (const auto& library : options.libraries) {
      const auto why = host_->load_library(library);
      INFO(library.string() << ": " << why.value_or(""));
      REQUIRE_FALSE(why);
    }
  }
  task_ = Task::build(def, *host_, {}, diags);
  INFO(diags.str());
  REQUIRE(task_);
  executor_ = std::make_unique<Executor>(*task_);
  const Status started = executor_->start();
  INFO(started.message);
  REQUIRE(started.ok);
  swap_ = std::make_unique<HotSwap>(*task_, *executor_, *host_,
                                    HotSwapOptions{options.task_file, {}, options.watch_period_s, options.allow_safety_changes});
}

Rig::~Rig() {
  swap_.reset();
  if (executor_ && executor_->started()) executor_->stop();
}

void Rig::cycle() {
  executor_->step_cycle(time_s_);
  time_s_ += task_->settings().period_s;
  swap_->apply_pending();
}

std::string Rig::command(const std::string& line) {
  auto reply = swap_->submit(line, "test");
  swap_->apply_pending();
  REQUIRE(reply.wait_for(std::chrono::seconds(0)) == std::future_status::ready);
  return reply.get();
}

bool Rig::cycle_until(const std::function<bool()>& done, std::chrono::milliseconds timeout,
                      std::chrono::milliseconds pause) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    cycle();
    if (done()) return true;
    std::this_thread::sleep_for(pause);
  }
  return false;
}

double Rig::value(std::string_view path, std::string_view port) const {
  const double* v = output<double>(path, port);
  return v ? *v : std::numeric_limits<double>::quiet_NaN();
}

const Component* Rig::component(std::string_view path) const {
  const std::size_t i = task_->find(path);
  return i == task_->nodes().size() ? nullptr : task_->nodes()[i].component.get();
}

std::string Rig::type_of(std::string_view path) const {
  const std::size_t i = task_->find(path);
  return i == task_->nodes().size() ? std::string() : task_->nodes()[i].type;
}

std::size_t resident_bytes() {
  std::ifstream in("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  in >> size >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

std::size_t mapped_files(const std::string& name) {
  std::ifstream in("/proc/self/maps");
  std::set<std::string> files;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string range, perms, offset, device, inode, path;
    fields >> range >> perms >> offset >> device >> inode;
    std::getline(fields >> std::ws, path);
    if (path.find(name) != std::string::npos) files.insert(device + ":" + inode);
  }
  return files.size();
}

}  // namespace agarre::hot_swap_test
