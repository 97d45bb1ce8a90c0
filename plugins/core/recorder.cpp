// Records every value of one connection, with its stamp, to a .agrec file
// (docs/recording-format.md), for offline regression tests with core.replay.
//
//          +-----------------+
//   in --->|  core.recorder  |
//          +-----------------+
#include <memory>

#include "agarre/host/recording.hpp"
#include "agarre/plugin.hpp"

namespace agarre::core {

class Recorder final : public Component {
 public:
  Recorder() {
    declare_parameter("file", file_, std::string(), "Recording file to create (.agrec)");
    declare_parameter("source", source_, std::string(), "Free text stored in the header, e.g. the connection");
  }
  Status configure() override {
    if (file_.empty()) return Status::refuse("parameter 'file' is empty: name the .agrec file to write");
    return Status::success();
  }
  Status start() override {
    const TypeTag t = in_.source_type();
    if (t.is_any()) return Status::refuse("input 'in' is not connected");
    if (!in_.effective()->serializable())
      return Status::refuse("values of type " + t.str() + " cannot be recorded: the type has no serializer");
    try {
      writer_ = std::make_unique<RecordingWriter>(file_, RecordingHeader{std::string(t.name), t.version, t.size, source_});
    } catch (const std::exception& e) {
      return Status::refuse(e.what());
    }
    return Status::success();
  }
  void step(const StepContext& ctx) override {
    if (!writer_ || !in_.effective()) return;
    writer_->write(*in_.effective(), ctx.cycle(), ctx.time_s());
  }
  void stop() override {
    if (writer_) writer_->flush();
    writer_.reset();
  }

 private:
  AnyInput& in_ = declare_any_input("in", "Connection to record (any serializable type)");
  std::string file_, source_;
  std::unique_ptr<RecordingWriter> writer_;
};

}  // namespace agarre::core

AGARRE_COMPONENT(agarre::core::Recorder, "core.recorder", "Records one connection's values to a .agrec file.")
