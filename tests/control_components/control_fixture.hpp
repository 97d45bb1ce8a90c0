// Control components in a task built in code, fed by a local component that writes whatever
// grasps, objects, tracking status and target the test sets; the components come from the real
// plugin. And the stereo views of the target library's test scene as port values.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agarre/component.hpp"
#include "agarre/control/port_types.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/host/executor.hpp"
#include "agarre/host/plugin_host.hpp"
#include "agarre/host/task.hpp"
#include "agarre/vision/port_types.hpp"
#include "target_scene.hpp"

namespace agarre::control::test {

// Writes each value that is set; absent otherwise.
class Feeder final : public Component {
 public:
  void step(const StepContext&) override;
  std::optional<grasp::SelectedGrasp> left_grasp, right_grasp;
  std::optional<vision::ObjectDescription> left_object, right_object;
  std::optional<std::string> tracking_status;
  std::optional<GraspTarget> target;

 private:
  Output<grasp::SelectedGrasp>& left_grasp_ =
      declare_output<grasp::SelectedGrasp>("left_grasp", "The test's left grasp");
  Output<grasp::SelectedGrasp>& right_grasp_ =
      declare_output<grasp::SelectedGrasp>("right_grasp", "The test's right grasp");
  Output<vision::ObjectDescription>& left_object_ =
      declare_output<vision::ObjectDescription>("left_object", "Left object");
  Output<vision::ObjectDescription>& right_object_ =
      declare_output<vision::ObjectDescription>("right_object", "Right object");
  Output<std::string>& tracking_status_ = declare_output<std::string>("tracking_status", "The test's tracking status");
  Output<GraspTarget>& target_ = declare_output<GraspTarget>("target", "The test's target");
};

using Settings = std::vector<std::pair<std::string, std::string>>;
using Wiring = std::vector<std::pair<std::string, std::string>>;  // ("path.port", "path.port"); the feeder is "feeder"

struct NodeSpec {
  std::string path;
  std::string type;
  Settings settings;
};

inline constexpr double kPeriodS = 0.04;

// feeder -> the nodes, in a task with period kPeriodS.
class Rig {
 public:
  // One component at path "under_test"; wiring (feeder output, component input).
  Rig(const std::string& type, const Wiring& wiring, const Settings& settings = {});
  Rig(const std::vector<NodeSpec>& nodes, const Wiring& edges);
  ~Rig();

  Feeder& feed() { return *feeder_; }
  void cycle();
  template <class T>
  const T* out(const std::string& port) const {
    return out<T>("under_test", port);
  }
  template <class T>
  const T* out(const std::string& path, const std::string& port) const;
  // The signals raised by the last cycle, as "name: detail".
  std::vector<std::string> signals() const;
  std::vector<std::string> signal_names() const;

 private:
  PluginHost host_;  // declared first: destroyed after the components it made
  Feeder* feeder_ = nullptr;
  std::unique_ptr<Task> task_;
  std::unique_ptr<Executor> executor_;
  double time_s_ = 0.0;
};

// Configures a fresh component of `type` with the parameters set; the refusal message, or empty.
std::string refusal(const std::string& type, const Settings& settings);

// A grasp with only its points set (all the control components read).
grasp::SelectedGrasp grasp_at(const vision::Pixel& p1, const vision::Pixel& p2);
// An object whose external contour is `contour`.
vision::ObjectDescription object_with(const std::vector<cv::Point2d>& contour);

// The scene's views as the feeder's values; `status` the tracking status line (none: absent).
void feed_views(Feeder& feeder, const testing::ObjectViews& views, std::optional<std::string> status);

// The scene's landmark (or another) written to a scratch file; returns its path.
std::string landmark_file(const std::string& name, const LandmarkImage& landmark = testing::scene_landmark());

// "name: detail" signals whose name is `name`.
int count_signals(const std::vector<std::string>& signals, const std::string& name);

}  // namespace agarre::control::test

#include "test_support.hpp"

template <class T>
const T* agarre::control::test::Rig::out(const std::string& path, const std::string& port) const {
  return agarre::test::output_value<T>(*task_, path, port);
}
