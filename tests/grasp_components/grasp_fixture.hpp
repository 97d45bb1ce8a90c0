// The grasp components in a task built in code: a feeder writing whatever object and image
// the test sets -> grasp.search -> grasp.annotate. The grasp components come from the real
// plugin; only the feeder is local, so that a test can hand the search any object.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "agarre/component.hpp"
#include "agarre/host/executor.hpp"
#include "agarre/host/plugin_host.hpp"
#include "agarre/host/task.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/port_types.hpp"

namespace agarre::grasp::test {

// Writes `object` and `image` when they are set; absent otherwise.
class ObjectFeeder final : public Component {
 public:
  void step(const StepContext&) override;
  std::optional<vision::ObjectDescription> object;
  cv::Mat image;

 private:
  Output<vision::ObjectDescription>& object_ = declare_output<vision::ObjectDescription>("object", "The test's object");
  Output<Image>& image_ = declare_output<Image>("image", "The test's image");
};

// ("search.param", "value") or ("annotate.param", "value") pairs.
using Settings = std::vector<std::pair<std::string, std::string>>;

class GraspPipeline {
 public:
  explicit GraspPipeline(const Settings& settings = {});
  ~GraspPipeline();

  // Runs one cycle on the object (none: absent) and image (empty: absent).
  void cycle(const std::optional<vision::ObjectDescription>& object, const cv::Mat& image = {});
  Task& task() { return *task_; }
  // The signals raised by the last cycle, as "name: detail".
  std::vector<std::string> signals() const;

 private:
  PluginHost host_;  // declared first: destroyed after the components it made
  ObjectFeeder* feeder_ = nullptr;
  std::unique_ptr<Task> task_;
  std::unique_ptr<Executor> executor_;
  double time_s_ = 0.0;
};

// Configures a fresh grasp.search with one parameter set; the refusal message, or empty.
std::string search_refusal(const std::string& parameter, const std::string& value);

// The largest object of a binary image (non-zero on objects), as the extractor describes it.
vision::ObjectDescription describe(const cv::Mat& binary);
vision::ObjectDescription rectangle_object(cv::Rect rect);
vision::ObjectDescription triangle_object();

}  // namespace agarre::grasp::test
