#include "control_fixture.hpp"

#include <algorithm>
#include <stdexcept>

#include "agarre/control/landmark_file.hpp"

namespace agarre::control::test {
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

std::pair<std::string, std::string> split(const std::string& endpoint) {
  const std::size_t dot = endpoint.find('.');
  if (dot == std::string::npos) throw std::logic_error("endpoint '" + endpoint + "' is not path.port");
  return {endpoint.substr(0, dot), endpoint.substr(dot + 1)};
}

}  // namespace

void Feeder::step(const StepContext&) {
  if (left_grasp) left_grasp_.write() = *left_grasp;
  if (right_grasp) right_grasp_.write() = *right_grasp;
  if (left_object) left_object_.write() = *left_object;
  if (right_object) right_object_.write() = *right_object;
  if (tracking_status) tracking_status_.write() = *tracking_status;
  if (target) target_.write() = *target;
}

Rig::Rig(const std::string& type, const Wiring& wiring, const Settings& settings)
    : Rig(std::vector<NodeSpec>{{"under_test", type, settings}}, [&] {
        Wiring edges;
        for (const auto& [from, to] : wiring) edges.emplace_back("feeder." + from, "under_test." + to);
        return edges;
      }()) {}

Rig::Rig(const std::vector<NodeSpec>& specs, const Wiring& wiring) {
  discovered(host_);
  std::vector<TaskNode> nodes(specs.size() + 1);
  auto feeder = make_local_component<Feeder>();
  feeder_ = static_cast<Feeder*>(feeder.get());
  nodes[0] = {"feeder", "test.feeder", {}, std::move(feeder)};
  for (std::size_t i = 0; i < specs.size(); ++i) {
    nodes[i + 1] = {specs[i].path, specs[i].type, {}, create(host_, specs[i].type)};
    for (const auto& [name, value] : specs[i].settings)
      if (auto e = nodes[i + 1].component->set_parameter_text(name, value))
        throw std::runtime_error(specs[i].path + "." + name + ": " + e->message);
  }
  for (auto& n : nodes)
    if (auto st = n.component->configure(); !st) throw std::runtime_error(n.path + " refused: " + st.message);
  auto index = [&](const std::string& path) {
    const auto it = std::find_if(nodes.begin(), nodes.end(), [&](const TaskNode& n) { return n.path == path; });
    if (it == nodes.end()) throw std::logic_error("no node '" + path + "' in the rig");
    return static_cast<std::size_t>(it - nodes.begin());
  };
  std::vector<FlatEdge> edges;
  for (const auto& [from, to] : wiring) {
    const auto [from_path, from_port] = split(from);
    const auto [to_path, to_port] = split(to);
    FlatEdge e;
    e.from = index(from_path);
    e.from_port = from_port;
    e.to = index(to_path);
    e.to_port = to_port;
    edges.push_back(e);
  }
  TaskSettings task_settings;
  task_settings.clock = ClockMode::free;
  task_settings.period_s = kPeriodS;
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
  time_s_ += kPeriodS;
}

std::vector<std::string> Rig::signals() const {
  std::vector<std::string> out;
  for (const auto& s : executor_->last_cycle_signals()) out.push_back(s.name + ": " + s.detail);
  return out;
}

std::vector<std::string> Rig::signal_names() const {
  std::vector<std::string> out;
  for (const auto& s : executor_->last_cycle_signals()) out.push_back(s.name);
  return out;
}

std::string refusal(const std::string& type, const Settings& settings) {
  PluginHost host;
  ComponentHandle c = create(discovered(host), type);
  for (const auto& [name, value] : settings)
    if (auto e = c->set_parameter_text(name, value)) return "parameter '" + name + "': " + e->message;
  const Status st = c->configure();
  return st ? std::string() : st.message;
}

grasp::SelectedGrasp grasp_at(const vision::Pixel& p1, const vision::Pixel& p2) {
  grasp::SelectedGrasp g;
  g.point1 = {p1.u_px, p1.v_px};
  g.point2 = {p2.u_px, p2.v_px};
  return g;
}

vision::ObjectDescription object_with(const std::vector<cv::Point2d>& contour) {
  vision::ObjectDescription o;
  o.contours.resize(1);
  o.contours[0].points = contour;
  return o;
}

void feed_views(Feeder& feeder, const testing::ObjectViews& views, std::optional<std::string> status) {
  feeder.left_grasp = grasp_at(views.view.g1.left, views.view.g2.left);
  feeder.right_grasp = grasp_at(views.view.g1.right, views.view.g2.right);
  feeder.left_object = object_with(views.left_contour);
  feeder.right_object = object_with(views.right_contour);
  feeder.tracking_status = std::move(status);
}

std::string landmark_file(const std::string& name, const LandmarkImage& landmark) {
  const std::string path = agarre::test::scratch_dir("control_components_" + name) + "/landmark.xml";
  std::string error;
  if (!write_landmark_file(landmark, path, &error)) throw std::runtime_error("cannot write " + path + ": " + error);
  return path;
}

int count_signals(const std::vector<std::string>& signals, const std::string& name) {
  return static_cast<int>(
      std::count_if(signals.begin(), signals.end(), [&](const std::string& s) { return s.rfind(name + ":", 0) == 0; }));
}

}  // namespace agarre::control::test
