// vision.camera: a live camera, a video file, a GStreamer pipeline or a stream, through
// cv::VideoCapture; one frame per cycle. Active sensing (thesis §7.3): a window given on `roi`
// (through a delayed connection) is stamped on the image as its roi.
//
//             +-----------------+
//   roi  ---->|  vision.camera  |--> image   agarre.Image
//             +-----------------+
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "active_window.hpp"
#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/failure_log.hpp"

namespace agarre::vision {

class Camera final : public Component {
 public:
  Camera() {
    declare_parameter("device", device_, 0, "Index of the capture device (/dev/video<N>); used when 'url' is empty")
        .range(0, 1023);
    declare_parameter("url", url_, std::string(),
                      "A video file, a GStreamer pipeline or a stream URL; when not empty it is opened instead of 'device'");
    declare_parameter("width", width_, 0, "Requested image width (0: the driver's default)").range(0, 16384).units("px");
    declare_parameter("height", height_, 0, "Requested image height (0: the driver's default)").range(0, 16384).units("px");
    declare_parameter("fps", fps_, 0.0, "Requested frame rate (0: the driver's default)").range(0.0, 1000.0).units("Hz");
    declare_parameter("grey", grey_, true, "Convert to grey (CV_8UC1); false keeps colour (CV_8UC3, BGR)");
    declare_parameter("camera", camera_, std::string("left"), "Camera name stamped on the images");
    declare_parameter("loop", loop_, false, "For a video file: start again at its first frame after the last one");
    declare_parameter("done_at_end", done_at_end_, true, "For a video file: raise 'done' at its end (without loop)");
  }

  ~Camera() override { capture_.release(); }

  // Opening here lets `agarre validate` say that a device is missing.
  Status configure() override { return open(); }

  Status start() override {
    ended_ = false;
    frames_ = 0;
    time_offset_s_ = 0.0;
    return capture_.isOpened() ? Status::success() : open();
  }

  void stop() override { capture_.release(); }

  void step(const StepContext& ctx) override {
    if (ended_ || !capture_.isOpened()) return;
    if (!capture_.read(frame_) || frame_.empty()) {
      if (!is_file_) {
        failures_.failed("no frame from " + source_name() + " (read failed)");
        return;
      }
      if (!loop_ || frames_ == 0) {
        ended_ = true;
        if (done_at_end_) ctx.raise(signal::done, "end of " + source_name() + " after " + std::to_string(frames_) + " frame(s)");
        return;
      }
      time_offset_s_ += static_cast<double>(frames_) / file_fps_;
      frames_ = 0;
      capture_.set(cv::CAP_PROP_POS_FRAMES, 0);
      if (!capture_.read(frame_) || frame_.empty()) throw std::runtime_error("cannot rewind " + source_name());
    }
    failures_.succeeded();
    // A file's frame is stamped with its time in the video; a live frame with the cycle's time.
    Image& image = is_file_ ? image_.write_at(time_offset_s_ + static_cast<double>(frames_) / file_fps_) : image_.write();
    ++frames_;
    if (grey_ && frame_.channels() == 3)
      cv::cvtColor(frame_, image.pixels, cv::COLOR_BGR2GRAY);
    else if (!grey_ && frame_.channels() == 1)
      cv::cvtColor(frame_, image.pixels, cv::COLOR_GRAY2BGR);
    else
      frame_.copyTo(image.pixels);
    image.camera = camera_;
    image.roi = requested_window(roi_, image.pixels.size());
  }

 private:
  std::string source_name() const {
    return url_.empty() ? "camera device " + std::to_string(device_) : "'" + url_ + "'";
  }

  // A file is opened by the decoders only (FFmpeg, then GStreamer): with CAP_ANY, OpenCV
  // 4.6 also probes the camera back-ends, gphoto2's among them, which scans the USB bus for
  // each file it cannot decode (and leaks what it found). Pipelines and URLs go to CAP_ANY.
  bool open_url() {
    if (!is_file_) return capture_.open(url_);
    for (const int api : {cv::CAP_FFMPEG, cv::CAP_GSTREAMER})
      if (capture_.open(url_, api) && capture_.isOpened()) return true;
    return false;
  }

  // A file is played frame by frame to its end; anything else is live.
  Status open() {
    capture_.release();
    const std::string device_file = "/dev/video" + std::to_string(device_);
    std::error_code ec;
    is_file_ = !url_.empty() && std::filesystem::is_regular_file(url_, ec);
    if (url_.empty() && !std::filesystem::exists(device_file, ec))  // V4L2: device N is /dev/videoN
      return Status::refuse("cannot open camera device " + std::to_string(device_) + " (" + device_file +
                            " does not exist)");
    const bool looks_like_file = url_.find("://") == std::string::npos && url_.find('!') == std::string::npos;
    if (!url_.empty() && looks_like_file && !std::filesystem::exists(url_, ec))
      return Status::refuse("cannot open '" + url_ + "' (no such file)");
    const bool opened = url_.empty() ? capture_.open(device_) : open_url();
    if (!opened || !capture_.isOpened()) {
      capture_.release();
      if (url_.empty())
        return Status::refuse("cannot open camera device " + std::to_string(device_) + " (" + device_file +
                              " exists but is busy or not a capture device)");
      return Status::refuse("cannot open '" + url_ + "'" + (is_file_ ? " (not a video file OpenCV can decode)" : ""));
    }
    if (!is_file_) {  // requests a file would ignore
      if (width_ > 0) capture_.set(cv::CAP_PROP_FRAME_WIDTH, width_);
      if (height_ > 0) capture_.set(cv::CAP_PROP_FRAME_HEIGHT, height_);
      if (fps_ > 0.0) capture_.set(cv::CAP_PROP_FPS, fps_);
    }
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    file_fps_ = fps > 0.0 ? fps : (fps_ > 0.0 ? fps_ : 25.0);
    const int got_width = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
    const int got_height = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
    if ((width_ > 0 && got_width != width_) || (height_ > 0 && got_height != height_))
      log(LogLevel::warn, source_name() + " gives " + std::to_string(got_width) + "x" + std::to_string(got_height) +
                              " images, not the requested width x height");
    return Status::success();
  }

  Input<cv::Rect>& roi_ = declare_input<cv::Rect>(
      "roi", "Window of the image to process (from last cycle's object, delayed); absent: whole image", Presence::optional);
  Output<Image>& image_ =
      declare_output<Image>("image", "The frame: a file's stamped with its time in the video, a live one with the cycle's");

  int device_, width_, height_;
  std::string url_, camera_;
  double fps_;
  bool grey_, loop_, done_at_end_;

  cv::VideoCapture capture_;
  cv::Mat frame_;  // reused by read() from cycle to cycle
  bool is_file_ = false;
  bool ended_ = false;
  std::uint64_t frames_ = 0;  // frames read since the file's (last) start
  double file_fps_ = 25.0;
  double time_offset_s_ = 0.0;
  FailureLog failures_{*this};
};

}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::Camera, "vision.camera",
                 "A camera, video file or stream through cv::VideoCapture (OpenCV).")
