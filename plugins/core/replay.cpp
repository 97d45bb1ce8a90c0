// Plays a .agrec recording back with the recorded time stamps; the output's type is the
// recorded one, fixed at configure time. Pacing: "cycle" gives one record per cycle (a
// regression test replays exactly what was recorded, cycle by cycle); "time" gives, each
// cycle, the newest record whose time stamp has been reached by the task clock, and
// nothing when no new record is due (a slower sensor replayed into a faster task).
//
//         +---------------+
//         |  core.replay  |--> out
//         +---------------+
#include <algorithm>
#include <memory>
#include <optional>

#include "agarre/host/recording.hpp"
#include "agarre/plugin.hpp"

namespace agarre::core {

class Replay final : public Component {
 public:
  Replay() {
    declare_parameter("file", file_, std::string(), "Recording file to play (.agrec)");
    declare_parameter("loop", loop_, false, "Start again at the end instead of staying absent");
    declare_parameter("done_at_end", done_at_end_, false, "Raise 'done' at the end of the recording");
    declare_parameter("pace", pace_, std::string("cycle"), "One record per cycle, or by recorded time stamps")
        .one_of({"cycle", "time"});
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
    lookahead_.reset();
    time_offset_s_ = first_time_s_ = last_time_s_ = records_ = 0;
    return Status::success();
  }
  void step(const StepContext& ctx) override {
    if (!reader_ || ended_) return;
    std::optional<RecordedValue> v;
    if (pace_ == "cycle") {
      v = next_record();
    } else {
      // Consume every record due by now; keep the first one not yet due for later cycles.
      if (!lookahead_) lookahead_ = next_record();
      while (lookahead_ && lookahead_->time_s <= ctx.time_s() + 1e-9) {
        v = std::move(lookahead_);
        lookahead_ = next_record();
      }
      if (!v && lookahead_) return;  // nothing due yet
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
  // Next record, wrapping around when looping; in time pace a wrapped recording is
  // shifted by its duration so that its stamps keep increasing.
  std::optional<RecordedValue> next_record() {
    auto v = reader_->next();
    if (!v && loop_) {
      reader_->rewind();
      time_offset_s_ = last_time_s_ + (last_time_s_ - first_time_s_) / std::max<double>(1.0, records_ - 1.0);
      v = reader_->next();
    }
    if (v) {
      if (records_++ == 0) first_time_s_ = v->time_s;
      v->time_s += time_offset_s_;
      last_time_s_ = v->time_s;
    }
    return v;
  }

  std::string file_, pace_;
  bool loop_, done_at_end_;
  std::optional<RecordedValue> lookahead_;
  double time_offset_s_ = 0.0, first_time_s_ = 0.0, last_time_s_ = 0.0;
  double records_ = 0;
  bool ended_ = false;
  std::unique_ptr<RecordingReader> reader_;
};

}  // namespace agarre::core

AGARRE_COMPONENT(agarre::core::Replay, "core.replay", "Plays a .agrec recording back at its time stamps.")
