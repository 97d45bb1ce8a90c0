// One tracking component in a task built in code, fed by a local component that writes whatever
// objects, grasp and image the test sets; the component comes from the real plugin. And
// synthetic objects: a plate moved by a known similarity.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "agarre/component.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/host/executor.hpp"
#include "agarre/host/plugin_host.hpp"
#include "agarre/host/task.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/port_types.hpp"

namespace agarre::tracking::test {

// Writes each value that is set; absent otherwise.
class Feeder final : public Component {
 public:
  void step(const StepContext&) override;
  std::optional<vision::ObjectDescription> object, other_object;
  std::optional<grasp::SelectedGrasp> grasp;
  std::optional<double> depth_m;
  cv::Mat image;

 private:
  Output<vision::ObjectDescription>& object_ = declare_output<vision::ObjectDescription>("object", "The test's object");
  Output<vision::ObjectDescription>& other_ = declare_output<vision::ObjectDescription>("other_object", "Another object");
  Output<grasp::SelectedGrasp>& grasp_ = declare_output<grasp::SelectedGrasp>("grasp", "The test's grasp");
  Output<Image>& image_ = declare_output<Image>("image", "The test's grey image");
  Output<double>& depth_ = declare_output<double>("depth_m", "The test's depth");
};

using Settings = std::vector<std::pair<std::string, std::string>>;
using Wiring = std::vector<std::pair<std::string, std::string>>;  // (feeder output, component input)

// feeder -> `type` (path "under_test").
class Rig {
 public:
  Rig(const std::string& type, const Wiring& wiring, const Settings& settings = {});
  ~Rig();

  Feeder& feed() { return *feeder_; }
  void cycle();
  template <class T>
  const T* out(const std::string& port) const;
  // The signals raised by the last cycle, as "name: detail".
  std::vector<std::string> signals() const;

 private:
  PluginHost host_;  // declared first: destroyed after the components it made
  Feeder* feeder_ = nullptr;
  std::unique_ptr<Task> task_;
  std::unique_ptr<Executor> executor_;
  double time_s_ = 0.0;
};

// Configures a fresh component of `type` with one parameter set; the refusal message, or empty.
std::string refusal(const std::string& type, const std::string& parameter, const std::string& value);

// A binary image of the 160x60 plate centred at `centre`, turned by `angle_deg` and scaled.
cv::Mat plate_image(cv::Point2d centre, double angle_deg, double scale = 1.0, cv::Size size = {480, 400});
// The plate's object, as the extractor describes it.
vision::ObjectDescription plate(cv::Point2d centre, double angle_deg, double scale = 1.0);
vision::ObjectDescription describe(const cv::Mat& binary);
// The image of a triangle (no grasp) and of a disk (no inertia axes).
vision::ObjectDescription triangle();

// Where the similarity that takes the plate from (c0, 0 deg, scale 1) to (c1, a1, s1) takes p.
cv::Point2d moved(cv::Point2d p, cv::Point2d c0, cv::Point2d c1, double angle_deg, double scale);

}  // namespace agarre::tracking::test

#include "test_support.hpp"

template <class T>
const T* agarre::tracking::test::Rig::out(const std::string& port) const {
  return agarre::test::output_value<T>(*task_, "under_test", port);
}
