#include "pipeline_fixture.hpp"

#include <stdexcept>

#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include "test_support.hpp"

namespace agarre::vision::test {
namespace {

ComponentHandle create(const PluginHost& host, const std::string& type) {
  std::string error;
  ComponentHandle c = host.create(type, error);
  if (!c) throw std::runtime_error("cannot create " + type + ": " + error);
  return c;
}

FlatEdge edge(std::size_t from, std::string from_port, std::size_t to, std::string to_port, unsigned delay = 0) {
  FlatEdge e;
  e.from = from;
  e.from_port = std::move(from_port);
  e.to = to;
  e.to_port = std::move(to_port);
  e.delay = delay;
  return e;
}

}  // namespace

Pipeline::Pipeline(const PipelineOptions& options) {
  host_.add_search_path(agarre::test::plugin_dir());
  Diagnostics diags;
  host_.discover(diags);
  std::vector<TaskNode> nodes(4);
  auto feeder = make_local_component<FrameFeeder>();
  feeder_ = static_cast<FrameFeeder*>(feeder.get());
  nodes[0] = {"feeder", "test.feeder", {}, std::move(feeder)};
  nodes[1] = {"binarize", options.binarizer, {}, create(host_, options.binarizer)};
  nodes[2] = {"extract", "vision.extract_objects", {}, create(host_, "vision.extract_objects")};
  nodes[3] = {"select", "vision.select_object", {}, create(host_, "vision.select_object")};
  for (const auto& [key, value] : options.settings) {
    const auto dot = key.find('.');
    const std::string node = key.substr(0, dot);
    for (auto& n : nodes) {
      if (n.path != node) continue;
      if (auto e = n.component->set_parameter_text(key.substr(dot + 1), value)) throw std::runtime_error(key + ": " + e->message);
    }
  }
  for (auto& n : nodes) {
    if (auto st = n.component->configure(); !st) throw std::runtime_error(n.path + " refused: " + st.message);
  }
  std::vector<FlatEdge> edges = {edge(0, "image", 1, "image"), edge(1, "binary", 2, "binary"), edge(2, "objects", 3, "objects")};
  if (options.active_sensing) edges.push_back(edge(3, "roi", 0, "roi", 1));
  TaskSettings settings;
  settings.clock = ClockMode::free;
  settings.period_s = 0.1;
  settings.threads = 1;
  task_ = Task::assemble(std::move(nodes), std::move(edges), settings, diags);
  if (!task_) throw std::runtime_error("pipeline refused:\n" + diags.str());
  executor_ = std::make_unique<Executor>(*task_);
  if (auto st = executor_->start(); !st) throw std::runtime_error("start refused: " + st.message);
}

Pipeline::~Pipeline() {
  if (executor_) executor_->stop();
}

void Pipeline::cycle(const cv::Mat& frame) {
  feeder_->frame = frame;
  executor_->step_cycle(time_s_);
  time_s_ += 0.1;
}

std::vector<std::string> Pipeline::signals() const {
  std::vector<std::string> out;
  for (const auto& s : executor_->last_cycle_signals()) out.push_back(s.name + ": " + s.detail);
  return out;
}

struct LogCapture::Impl {
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(1000);
  std::shared_ptr<spdlog::logger> previous = spdlog::default_logger();
};

LogCapture::LogCapture() : impl_(std::make_unique<Impl>()) {
  auto logger = std::make_shared<spdlog::logger>("capture", impl_->sink);
  logger->set_level(spdlog::level::debug);
  spdlog::set_default_logger(logger);
}

LogCapture::~LogCapture() { spdlog::set_default_logger(impl_->previous); }

std::vector<std::string> LogCapture::lines() const { return impl_->sink->last_formatted(); }

std::size_t LogCapture::count(const std::string& text) const {
  std::size_t n = 0;
  for (const auto& line : lines()) n += line.find(text) != std::string::npos;
  return n;
}

}  // namespace agarre::vision::test
