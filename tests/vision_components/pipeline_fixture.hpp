// A perception pipeline built in code around a frame the test sets: feeder -> binarize ->
// extract -> select, optionally with the active-sensing loop (select.roi -> feeder.roi, one
// cycle late). The vision components come from the real plugin; only the feeder is local, so
// that a test can hand the pipeline any image, including broken ones.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "agarre/component.hpp"
#include "agarre/host/executor.hpp"
#include "agarre/host/plugin_host.hpp"
#include "agarre/host/task.hpp"
#include "agarre/types/image.hpp"

namespace agarre::vision::test {

// A sensor whose next image is whatever the test put in `frame` (absent while it is empty and
// `send_empty` is false). Like a camera with a hardware window, it stamps the region of
// interest it was given on its roi input.
class FrameFeeder final : public Component {
 public:
  void step(const StepContext&) override {
    if (frame.empty() && !send_empty) return;
    Image& out = image_.write();
    out.pixels = frame;  // shares the test's matrix: the feeder never writes into it
    out.camera = "left";
    const cv::Rect* window = roi_.get();
    out.roi = window ? *window : cv::Rect();
    ++frames_sent;
  }
  cv::Mat frame;
  bool send_empty = false;
  int frames_sent = 0;

 private:
  Input<cv::Rect>& roi_ = declare_input<cv::Rect>("roi", "Window to stamp on the next image", Presence::optional);
  Output<Image>& image_ = declare_output<Image>("image", "The test's frame");
};

struct PipelineOptions {
  std::string binarizer = "vision.binarize_histogram";
  bool active_sensing = false;  // select.roi -> feeder.roi with delay 1
  // type.param=value settings: "binarize.polarity=dark_objects", "select.criterion=closest".
  std::vector<std::pair<std::string, std::string>> settings;
};

class Pipeline {
 public:
  explicit Pipeline(const PipelineOptions& options = {});
  ~Pipeline();

  // Runs one cycle on `frame`.
  void cycle(const cv::Mat& frame);
  FrameFeeder& feeder() { return *feeder_; }
  Task& task() { return *task_; }
  Executor& executor() { return *executor_; }
  // The signals raised by the last cycle, as "name: detail".
  std::vector<std::string> signals() const;

 private:
  PluginHost host_;  // declared first: destroyed after the components it made
  FrameFeeder* feeder_ = nullptr;
  std::unique_ptr<Task> task_;
  std::unique_ptr<Executor> executor_;
  double time_s_ = 0.0;
};

// Captures what components log while it lives (the default spdlog logger's messages).
class LogCapture {
 public:
  LogCapture();
  ~LogCapture();
  std::vector<std::string> lines() const;
  // The number of captured lines containing `text`.
  std::size_t count(const std::string& text) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace agarre::vision::test
