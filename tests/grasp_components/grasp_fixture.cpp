#include "grasp_fixture.hpp"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/port_types.hpp"
#include "test_support.hpp"

namespace agarre::grasp::test {
namespace {

ComponentHandle create(const PluginHost& host, const std::string& type) {
  std::string error;
  ComponentHandle c = host.create(type, error);
  if (!c) throw std::runtime_error("cannot create " + type + ": " + error);
  return c;
}

FlatEdge edge(std::size_t from, std::string from_port, std::size_t to, std::string to_port) {
  FlatEdge e;
  e.from = from;
  e.from_port = std::move(from_port);
  e.to = to;
  e.to_port = std::move(to_port);
  return e;
}

PluginHost& discovered(PluginHost& host) {
  host.add_search_path(agarre::test::plugin_dir());
  Diagnostics diags;
  host.discover(diags);
  return host;
}

}  // namespace

void ObjectFeeder::step(const StepContext&) {
  if (object) object_.write() = *object;
  if (!image.empty()) {
    Image& out = image_.write();
    out.pixels = image;  // shares the test's matrix: nobody writes into it
    out.camera = "left";
  }
}

GraspPipeline::GraspPipeline(const Settings& settings) {
  discovered(host_);
  std::vector<TaskNode> nodes(3);
  auto feeder = make_local_component<ObjectFeeder>();
  feeder_ = static_cast<ObjectFeeder*>(feeder.get());
  nodes[0] = {"feeder", "test.feeder", {}, std::move(feeder)};
  nodes[1] = {"search", "grasp.search", {}, create(host_, "grasp.search")};
  nodes[2] = {"annotate", "grasp.annotate", {}, create(host_, "grasp.annotate")};
  for (const auto& [key, value] : settings) {
    const auto dot = key.find('.');
    for (auto& n : nodes)
      if (n.path == key.substr(0, dot))
        if (auto e = n.component->set_parameter_text(key.substr(dot + 1), value)) throw std::runtime_error(key + ": " + e->message);
  }
  for (auto& n : nodes)
    if (auto st = n.component->configure(); !st) throw std::runtime_error(n.path + " refused: " + st.message);
  std::vector<FlatEdge> edges = {edge(0, "object", 1, "object"), edge(0, "image", 2, "image"),
                                 edge(1, "candidates", 2, "candidates"), edge(1, "grasp", 2, "grasp")};
  TaskSettings task_settings;
  task_settings.clock = ClockMode::free;
  task_settings.period_s = 0.1;
  task_settings.threads = 1;
  Diagnostics diags;
  task_ = Task::assemble(std::move(nodes), std::move(edges), task_settings, diags);
  if (!task_) throw std::runtime_error("pipeline refused:\n" + diags.str());
  executor_ = std::make_unique<Executor>(*task_);
  if (auto st = executor_->start(); !st) throw std::runtime_error("start refused: " + st.message);
}

GraspPipeline::~GraspPipeline() {
  if (executor_) executor_->stop();
}

void GraspPipeline::cycle(const std::optional<vision::ObjectDescription>& object, const cv::Mat& image) {
  feeder_->object = object;
  feeder_->image = image;
  executor_->step_cycle(time_s_);
  time_s_ += 0.1;
}

std::vector<std::string> GraspPipeline::signals() const {
  std::vector<std::string> out;
  for (const auto& s : executor_->last_cycle_signals()) out.push_back(s.name + ": " + s.detail);
  return out;
}

std::string search_refusal(const std::string& parameter, const std::string& value) {
  PluginHost host;
  ComponentHandle search = create(discovered(host), "grasp.search");
  if (auto e = search->set_parameter_text(parameter, value)) return "set_parameter: " + e->message;
  const Status st = search->configure();
  return st ? std::string() : st.message;
}

vision::ObjectDescription describe(const cv::Mat& binary) {
  vision::ObjectExtractor extractor;
  vision::ObjectList list;
  if (!extractor.extract(binary, list).ok || list.objects.empty()) throw std::runtime_error("no object in the test image");
  return *std::max_element(list.objects.begin(), list.objects.end(), [](const auto& a, const auto& b) {
    return a.moments.area_px2 < b.moments.area_px2;
  });
}

vision::ObjectDescription rectangle_object(cv::Rect rect) {
  cv::Mat binary(400, 400, CV_8UC1, cv::Scalar(0));
  cv::rectangle(binary, rect, cv::Scalar(255), cv::FILLED);
  return describe(binary);
}

vision::ObjectDescription triangle_object() {
  cv::Mat binary(400, 400, CV_8UC1, cv::Scalar(0));
  const std::vector<cv::Point> vertices = {{200, 60}, {339, 300}, {61, 300}};  // equilateral
  cv::fillPoly(binary, std::vector<std::vector<cv::Point>>{vertices}, cv::Scalar(255));
  return describe(binary);
}

}  // namespace agarre::grasp::test
