#include "tracking_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "agarre/vision/object_extractor.hpp"

namespace agarre::tracking::test {
namespace {

PluginHost& discovered(PluginHost& host) {
  host.add_search_path(agarre::test::plugin_dir());
  Diagnostics diags;
  host.discover(diags);
  return host;
}

ComponentHandle create(const PluginHost& host, const std::string& type) {
  std::string error;
  ComponentHandle c = host.create(type, error);
  if (!c) throw std::runtime_error("cannot create " + type + ": " + error);
  return c;
}

}  // namespace

void Feeder::step(const StepContext&) {
  if (object) object_.write() = *object;
  if (other_object) other_.write() = *other_object;
  if (grasp) grasp_.write() = *grasp;
  if (depth_m) depth_.write() = *depth_m;
  if (!image.empty()) {
    Image& out = image_.write();
    out.pixels = image;  // shares the test's matrix: nobody writes into it
    out.camera = "left";
  }
}

Rig::Rig(const std::string& type, const Wiring& wiring, const Settings& settings) {
  discovered(host_);
  std::vector<TaskNode> nodes(2);
  auto feeder = make_local_component<Feeder>();
  feeder_ = static_cast<Feeder*>(feeder.get());
  nodes[0] = {"feeder", "test.feeder", {}, std::move(feeder)};
  nodes[1] = {"under_test", type, {}, create(host_, type)};
  for (const auto& [name, value] : settings)
    if (auto e = nodes[1].component->set_parameter_text(name, value)) throw std::runtime_error(name + ": " + e->message);
  for (auto& n : nodes)
    if (auto st = n.component->configure(); !st) throw std::runtime_error(n.path + " refused: " + st.message);
  std::vector<FlatEdge> edges;
  for (const auto& [from, to] : wiring) {
    FlatEdge e;
    e.from = 0;
    e.from_port = from;
    e.to = 1;
    e.to_port = to;
    edges.push_back(e);
  }
  TaskSettings task_settings;
  task_settings.clock = ClockMode::free;
  task_settings.period_s = 0.1;
  task_settings.threads = 1;
  Diagnostics diags;
  task_ = Task::assemble(std::move(nodes), std::move(edges), task_settings, diags);
  if (!task_) throw std::runtime_error("rig refused:\n" + diags.str());
  executor_ = std::make_unique<Executor>(*task_);
  if (auto st = executor_->start(); !st) throw std::runtime_error("start refused: " + st.message);
}

Rig::~Rig() {
  if (executor_) executor_->stop();
}

void Rig::cycle() {
  executor_->step_cycle(time_s_);
  time_s_ += 0.1;
}

std::vector<std::string> Rig::signals() const {
  std::vector<std::string> out;
  for (const auto& s : executor_->last_cycle_signals()) out.push_back(s.name + ": " + s.detail);
  return out;
}

std::string refusal(const std::string& type, const std::string& parameter, const std::string& value) {
  PluginHost host;
  ComponentHandle c = create(discovered(host), type);
  if (auto e = c->set_parameter_text(parameter, value)) return "set_parameter: " + e->message;
  const Status st = c->configure();
  return st ? std::string() : st.message;
}

cv::Mat plate_image(cv::Point2d centre, double angle_deg, double scale, cv::Size size) {
  cv::Mat binary(size, CV_8UC1, cv::Scalar(0));
  const cv::RotatedRect r(cv::Point2f(static_cast<float>(centre.x), static_cast<float>(centre.y)),
                          cv::Size2f(static_cast<float>(160 * scale), static_cast<float>(60 * scale)),
                          static_cast<float>(angle_deg));
  cv::Point2f corners[4];
  r.points(corners);
  std::vector<cv::Point> polygon;
  for (const cv::Point2f& p : corners) polygon.emplace_back(cvRound(p.x), cvRound(p.y));
  cv::fillPoly(binary, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255), cv::LINE_AA);
  cv::threshold(binary, binary, 127, 255, cv::THRESH_BINARY);
  return binary;
}

vision::ObjectDescription describe(const cv::Mat& binary) {
  vision::ObjectExtractor extractor;
  vision::ObjectList list;
  if (!extractor.extract(binary, list).ok || list.objects.empty()) throw std::runtime_error("no object in the test image");
  return *std::max_element(list.objects.begin(), list.objects.end(), [](const auto& a, const auto& b) {
    return a.moments.area_px2 < b.moments.area_px2;
  });
}

vision::ObjectDescription plate(cv::Point2d centre, double angle_deg, double scale) {
  return describe(plate_image(centre, angle_deg, scale));
}

vision::ObjectDescription triangle() {
  cv::Mat binary(400, 400, CV_8UC1, cv::Scalar(0));
  const std::vector<cv::Point> vertices = {{200, 60}, {339, 300}, {61, 300}};  // equilateral
  cv::fillPoly(binary, std::vector<std::vector<cv::Point>>{vertices}, cv::Scalar(255));
  return describe(binary);
}

cv::Point2d moved(cv::Point2d p, cv::Point2d c0, cv::Point2d c1, double angle_deg, double scale) {
  // cv::RotatedRect turns clockwise on the screen for a positive angle (v down).
  const double a = angle_deg * std::numbers::pi / 180.0;
  const cv::Point2d d = p - c0;
  return c1 + scale * cv::Point2d(d.x * std::cos(a) - d.y * std::sin(a), d.x * std::sin(a) + d.y * std::cos(a));
}

}  // namespace agarre::tracking::test
