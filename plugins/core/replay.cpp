// Plays a .agrec recording back: one value per cycle, in order, with the recorded time
// stamps; the output's type is the recorded one, fixed at configure time.
//
//         +---------------+
//         |  core.replay  |--> out
//         +---------------+
#include <memory>

#include "agarre/host/recording.hpp"
#include "agarre/plugin.hpp"

namespace agarre::core {

class Replay final : public Component {
 public:
  Replay() {
    declare_parameter("file", file_, std::string(), "Recording file to play (.agrec)");
    declare_parameter("loop", loop_, false, "Start again at the end instead of staying absent");
    declare_parameter("done_at_end", done_at_end_, false, "Raise 'done' at the end of the recording");
  }
  Status configure() override {
    if (file_.empty()) return Status::refuse("parameter 'file' is empty: name the .agrec file to play");
    try {
      reader_ = std::make_unique<RecordingReader>(file_);
    } catch (const std::exception& e) {
      return Status::refuse(e.what());
    }
    const auto& h = reader_->header();
    out_.declare_type(h.type_name, h.type_version, h.type_size);
    return Status::success();
  }
  Status start() override {
    if (reader_) reader_->rewind();
    ended_ = false;
    return Status::success();
  }
  void step(const StepContext& ctx) override {
    if (!reader_ || ended_) return;
    auto v = reader_->next();
    if (!v && loop_) {
      reader_->rewind();
      v = reader_->next();
    }
    if (!v) {
      ended_ = true;
      if (done_at_end_) ctx.raise(signal::done, "end of " + file_);
      return;
    }
    if (!v->present) return;
    ByteReader r(v->bytes.data(), v->bytes.size());
    try {
      out_.write_encoded(r, Stamp{ctx.cycle(), v->time_s});
    } catch (const DecodeError& e) {
      throw std::runtime_error("'" + file_ + "': cannot decode the value of cycle " + std::to_string(v->cycle) + ": " + e.what());
    }
  }

 private:
  DynamicOutput& out_ = declare_dynamic_output("out", "The recorded values, with their recorded time stamps");
  std::string file_;
  bool loop_, done_at_end_;
  bool ended_ = false;
  std::unique_ptr<RecordingReader> reader_;
};

}  // namespace agarre::core

AGARRE_COMPONENT(agarre::core::Replay, "core.replay", "Plays a .agrec recording back at its time stamps.")
