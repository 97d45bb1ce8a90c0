// vision.frame_writer: the output end of the data viewers (thesis §6.6). Writes the images it
// receives as numbered PNG files with a times.txt index, as a video, and to a window when a
// display exists (agarre::vision::FrameSink).
//
//           +-----------------------+
//   image ->|  vision.frame_writer  |
//           +-----------------------+
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/frame_sink.hpp"

namespace agarre::vision {

class FrameWriter final : public Component {
 public:
  FrameWriter() {
    declare_parameter("folder", options_.folder, std::string(),
                      "Folder of the PNG frames <prefix><index as %06d>.png and their times.txt index; "
                      "created when missing; empty: no PNG files");
    declare_parameter("prefix", options_.prefix, std::string("frame_"), "Start of each PNG file name (no '/')");
    declare_parameter("video", options_.video, std::string(),
                      "Video file: .avi (MJPG codec) or .mp4 (mp4v codec); empty: no video");
    declare_parameter("fps", options_.fps, 10.0, "Frame rate stored in the video").range(0.1, 1000.0).units("1/s");
    declare_parameter("every", every_, 1, "Write every n-th image received (1: all of them)").range(1, 1000000);
    declare_parameter("window", window_, std::string("auto"),
                      "Show the frames in a window: auto (only when DISPLAY or WAYLAND_DISPLAY is set), on, off")
        .one_of({"auto", "on", "off"});
    declare_parameter("title", options_.title, std::string("agarre"), "Title of the window");
  }

  Status configure() override {
    options_.window = window_ == "on" ? WindowMode::on : window_ == "off" ? WindowMode::off : WindowMode::automatic;
    if (options_.folder.empty() && options_.video.empty() && options_.window == WindowMode::off)
      return Status::refuse("nothing to write: parameters 'folder' and 'video' are empty and 'window' is off; "
                            "name a folder, a video file, or set window to auto or on");
    return refusal(FrameSink::check(options_));
  }

  Status start() override {
    received_ = 0;
    repeated_ = 0;
    if (Status s = refusal(sink_.open(options_)); !s) return s;
    if (options_.folder.empty() && options_.video.empty() && !sink_.window_open())
      log(LogLevel::warn, "no display for the window and no 'folder' or 'video': nothing will be written");
    return Status::success();
  }

  void step(const StepContext&) override {
    const Image* image = image_.get();
    if (image == nullptr) return;
    if (received_++ % static_cast<std::uint64_t>(every_) != 0) return;
    const double time_s = image_.stamp().time_s;
    // The same image offered again (a held sensor value): its time is already in times.txt.
    if (sink_.last_time_s() && time_s <= *sink_.last_time_s()) {
      ++repeated_;
      return;
    }
    if (std::string error = sink_.write(image->pixels, time_s); !error.empty())
      throw std::runtime_error(error);  // reported by the executor as this component's failure
  }

  void stop() override {
    std::string summary = sink_.summary();
    if (repeated_ > 0) summary += "; " + std::to_string(repeated_) + " image(s) with an old time stamp skipped";
    sink_.close();
    log(LogLevel::info, summary);
  }

 private:
  static Status refusal(const std::optional<FrameSinkProblem>& problem) {
    if (!problem) return Status::success();
    return Status::refuse("parameter '" + problem->option + "': " + problem->message);
  }

  Input<Image>& image_ = declare_input<Image>("image", "Frame to write: 8-bit grey, BGR or BGRA");
  FrameSinkOptions options_;
  std::string window_ = "auto";
  int every_ = 1;
  FrameSink sink_;
  std::uint64_t received_ = 0;
  std::uint64_t repeated_ = 0;
};

}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::FrameWriter, "vision.frame_writer",
                 "Writes images as PNG frames with a times.txt index, an AVI/MP4 video, and a window when a display exists.")
