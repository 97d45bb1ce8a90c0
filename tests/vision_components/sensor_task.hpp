// A task loaded from XML text and stepped cycle by cycle, for the tests of the vision sensors:
// read any output in place, feed a region of interest to an input as a delayed connection
// would, and see the signals raised.
#pragma once

#include <catch2/catch.hpp>
#include <memory>
#include <string>

#include "agarre/host/executor.hpp"
#include "agarre/types/image.hpp"
#include "test_support.hpp"

namespace agarre::vision::test {

class SensorTask {
 public:
  // `components` is the <component> elements of a task with a free clock of `period_s`.
  explicit SensorTask(const std::string& components, double period_s = 0.1) : period_s_(period_s) {
    loaded_ = agarre::test::load_text("<task name=\"sensors\"><clock mode=\"free\" period=\"" + std::to_string(period_s) +
                                      "\"/>" + components + "</task>");
    INFO(loaded_.errors());
    REQUIRE(loaded_.task);
  }
  ~SensorTask() {
    if (executor_) executor_->stop();
  }

  // The errors of loading `components`, for tasks meant to be refused ("" when it loaded).
  static std::string refusal(const std::string& components) {
    const auto l = agarre::test::load_text("<task name=\"sensors\"><clock mode=\"free\"/>" + components + "</task>");
    return l.task ? std::string() : l.errors();
  }

  // Makes the test the source of `path` ("cam.roi"): the value set with set_roi(), or absent.
  void feed_roi(const std::string& path) {
    InputBase* in = component(path)->find_input(port(path));
    REQUIRE(in != nullptr);
    in->bind(&roi_slot_, 0);
  }
  void set_roi(const cv::Rect& roi) {
    roi_slot_.value = roi;
    roi_slot_.mark_present(Stamp{});
  }
  void clear_roi() { roi_slot_.clear(); }

  // Starts the task on the first call, then runs one cycle.
  void step() {
    if (!executor_) {
      executor_ = std::make_unique<Executor>(*loaded_.task);
      const Status started = executor_->start();
      INFO(started.message);
      REQUIRE(started);
    }
    executor_->step_cycle(static_cast<double>(executor_->cycle()) * period_s_);
  }

  // The value of output `path` ("seq.left") this cycle, or nullptr when absent.
  template <class T>
  const T* value(const std::string& path) const {
    const OutputBase* out = output(path);
    return out->present() ? &static_cast<const TypedSlot<T>*>(out->slot())->value : nullptr;
  }
  Stamp stamp(const std::string& path) const { return output(path)->slot()->stamp(); }

  Executor& executor() { return *executor_; }
  bool raised(std::string_view name) const {
    for (const Signal& s : executor_->last_cycle_signals())
      if (s.name == name) return true;
    return false;
  }
  std::string signal_detail(std::string_view name) const {
    for (const Signal& s : executor_->last_cycle_signals())
      if (s.name == name) return s.detail;
    return {};
  }

 private:
  static std::string port(const std::string& path) { return path.substr(path.find('.') + 1); }
  Component* component(const std::string& path) const {
    const std::size_t i = loaded_.task->find(path.substr(0, path.find('.')));
    REQUIRE(i < loaded_.task->nodes().size());
    return loaded_.task->nodes()[i].component.get();
  }
  const OutputBase* output(const std::string& path) const {
    const OutputBase* out = component(path)->find_output(port(path));
    REQUIRE(out != nullptr);
    return out;
  }

  double period_s_;
  agarre::test::Loaded loaded_;
  std::unique_ptr<Executor> executor_;
  TypedSlot<cv::Rect> roi_slot_;
};

}  // namespace agarre::vision::test
