// Where the data viewers' frames go (thesis §6.6): numbered PNG files with a time index, a
// video file, and an on-screen window when a display exists.
#pragma once

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>
#include <opencv2/videoio.hpp>

namespace agarre::vision {

enum class WindowMode {
  automatic,  // a window when a display exists (DISPLAY or WAYLAND_DISPLAY set), else none
  on,         // a window; no display is an error
  off,        // never a window
};

struct FrameSinkOptions {
  // PNG frames go to <folder>/<prefix><index as %06d>.png, indexed from 0, with the index
  // <folder>/times.txt (format below). Empty: no PNG files. Created when missing.
  std::string folder;
  std::string prefix = "frame_";  // a file-name prefix: no '/'
  // Video file: ".avi" is written with the MJPG codec, ".mp4" with mp4v (case-insensitive
  // extension). Empty: no video. Its folder is created when missing.
  std::string video;
  double fps = 10.0;  // of the video, frames per second (> 0)
  WindowMode window = WindowMode::automatic;
  std::string title = "agarre";  // of the window
};

// What is wrong with the options: `option` is the name of the FrameSinkOptions field
// ("folder", "prefix", "video", "fps", "window"), `message` a sentence saying what and
// what would be valid.
struct FrameSinkProblem {
  std::string option;
  std::string message;
};

// True when DISPLAY or WAYLAND_DISPLAY is set and not empty.
bool display_available();

// Lowercase extension of a video path with its dot (".avi"), or "" when it has none.
std::string video_extension(const std::string& path);
// The name a video is written under until it is closed: "run.avi" -> "run.partial.avi".
std::string partial_video_path(const std::string& video);

// Writes frames (8-bit grey, BGR or BGRA) to the outputs chosen in the options.
//
// times.txt: one line per PNG frame, "<file name> <time_s>", the file name relative to the
// folder and the time in seconds with 6 decimals, in the order written; lines starting with
// '#' are comments (the file starts with one naming the format). Sequence players read this
// same format.
//
// The video's frame size is that of the first frame written. A later frame of another size
// is resized into it (counted in resized_frames()), so that one run gives one playable
// video; the PNG files keep every frame's own size. Grey frames are stored as BGR video.
//
// Not copyable: it owns open files, a video writer and a window.
class FrameSink final {
 public:
  FrameSink() = default;
  FrameSink(const FrameSink&) = delete;
  FrameSink& operator=(const FrameSink&) = delete;
  ~FrameSink() { close(); }

  // Checks the options without writing anything (configure, `agarre validate`): the prefix,
  // the video extension, that the folders exist or can be created, and the window rule.
  // open() then creates the folders and tries the codec (a short probe file, removed).
  static std::optional<FrameSinkProblem> check(const FrameSinkOptions& options);

  // check(), then opens times.txt (truncated) and the window; the video opens on the first
  // frame, when its size is known. Closes what was open before. Frames count from 0 again.
  std::optional<FrameSinkProblem> open(const FrameSinkOptions& options);

  // Time of the last frame written, if any.
  std::optional<double> last_time_s() const { return last_time_s_; }
  // Writes one frame at `time_s`. Returns an empty string, or what failed (a PNG not
  // written, the video writer not opening, an unsupported image type, a time not after the
  // previous frame's: times.txt lists strictly increasing times); a failed frame is not
  // counted.
  std::string write(const cv::Mat& frame, double time_s);

  // Releases the video (finishing the file), closes times.txt and the window.
  void close();

  std::uint64_t frames_written() const { return frames_; }
  std::uint64_t resized_frames() const { return resized_; }
  bool window_open() const { return window_open_; }
  const FrameSinkOptions& options() const { return options_; }
  // One sentence: how many frames went where.
  std::string summary() const;

 private:
  std::string write_png(const cv::Mat& frame, double time_s);
  std::string write_video(const cv::Mat& frame);

  FrameSinkOptions options_;
  std::ofstream times_;
  cv::VideoWriter video_;
  cv::Size video_size_;
  cv::Mat colour_;   // the frame as BGR, for the video
  cv::Mat resized_frame_;
  std::optional<double> last_time_s_;
  std::uint64_t frames_ = 0;
  std::uint64_t resized_ = 0;
  bool window_open_ = false;
  bool is_open_ = false;
};

}  // namespace agarre::vision
