// Frame sink: PNG files with a time index, a video through cv::VideoWriter, a HighGUI
// window. Every failure becomes a message; OpenCV exceptions are caught at this boundary.
#include "agarre/vision/frame_sink.hpp"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <system_error>

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/vision/drawing.hpp"

namespace agarre::vision {

namespace fs = std::filesystem;

namespace {

constexpr const char* kTimesFile = "times.txt";

struct VideoCodec {
  int fourcc;
  const char* name;
};

std::optional<VideoCodec> codec_for(const std::string& extension) {
  if (extension == ".avi") return VideoCodec{cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), "MJPG"};
  if (extension == ".mp4") return VideoCodec{cv::VideoWriter::fourcc('m', 'p', '4', 'v'), "mp4v"};
  return std::nullopt;
}

bool set(const char* variable) {
  const char* value = std::getenv(variable);
  return value != nullptr && *value != '\0';
}

// Creates `folder` when missing and checks that files can be made in it.
std::optional<std::string> prepare_folder(const fs::path& folder, const char* what) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) return "cannot create the " + std::string(what) + " '" + folder.string() + "': " + ec.message();
  if (!fs::is_directory(folder, ec)) return "'" + folder.string() + "' exists and is not a folder";
  if (::access(folder.c_str(), W_OK) != 0)
    return "cannot write into the " + std::string(what) + " '" + folder.string() + "': permission denied";
  return std::nullopt;
}

// Without creating anything (configure, `agarre validate`): the folder exists and is
// writable, or its nearest existing ancestor is a folder it could be created in.
std::optional<std::string> creatable_folder(const fs::path& folder, const char* what) {
  std::error_code ec;
  fs::path p = fs::absolute(folder, ec);
  while (!p.empty() && !fs::exists(p, ec) && p != p.parent_path()) p = p.parent_path();
  if (!fs::is_directory(p, ec))
    return "cannot create the " + std::string(what) + " '" + folder.string() + "': '" + p.string() + "' is not a folder";
  if (::access(p.c_str(), W_OK) != 0)
    return "cannot create or write into the " + std::string(what) + " '" + folder.string() + "': '" + p.string() + "' is not writable";
  return std::nullopt;
}

bool supported_frame(const cv::Mat& frame) {
  return frame.type() == CV_8UC1 || frame.type() == CV_8UC3 || frame.type() == CV_8UC4;
}

std::string frame_name(const std::string& prefix, std::uint64_t index) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06llu", static_cast<unsigned long long>(index));
  return prefix + digits + ".png";
}

// Opens a writer on a small probe file next to the video, so that a missing encoder is found
// before the run (and a video left by a previous run is not touched).
std::optional<std::string> probe_video_writer(const fs::path& video, const VideoCodec& codec, double fps) {
  const fs::path probe = video.parent_path() / ("." + video.stem().string() + ".probe" + video.extension().string());
  bool opened = false;
  std::string error;
  try {
    cv::VideoWriter writer(probe.string(), codec.fourcc, fps, cv::Size(16, 16), true);
    opened = writer.isOpened();
  } catch (const cv::Exception& e) {
    error = e.what();
  }
  std::error_code ec;
  fs::remove(probe, ec);
  if (opened) return std::nullopt;
  return "cannot open a video writer for '" + video.string() + "' with the " + codec.name +
         " codec (OpenCV has no encoder for it here" + (error.empty() ? "" : ": " + error) +
         "); try the other extension (.avi: MJPG, .mp4: mp4v)";
}

}  // namespace

bool display_available() { return set("DISPLAY") || set("WAYLAND_DISPLAY"); }

std::string partial_video_path(const std::string& video) {
  const fs::path p(video);
  return (p.parent_path() / (p.stem().string() + ".partial" + p.extension().string())).string();
}

std::string video_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::optional<FrameSinkProblem> FrameSink::check(const FrameSinkOptions& o) {
  if (o.prefix.find('/') != std::string::npos)
    return FrameSinkProblem{"prefix", "'" + o.prefix + "' contains '/': the prefix is part of a file name, "
                                      "put folders in 'folder'"};
  if (!(o.fps > 0.0) || !std::isfinite(o.fps))
    return FrameSinkProblem{"fps", "must be a positive number of frames per second, got " + std::to_string(o.fps)};
  if (!o.folder.empty())
    if (auto problem = creatable_folder(o.folder, "frame folder")) return FrameSinkProblem{"folder", *problem};
  if (!o.video.empty()) {
    const std::string ext = video_extension(o.video);
    const auto codec = codec_for(ext);
    if (!codec)
      return FrameSinkProblem{"video", "'" + o.video + "' has " +
                                           (ext.empty() ? std::string("no extension") : "the extension '" + ext + "'") +
                                           ": use .avi (MJPG) or .mp4 (mp4v)"};
    const fs::path video(o.video);
    if (video.filename().string() == ext)  // "/tmp/.avi" names no file
      return FrameSinkProblem{"video", "'" + o.video + "' names no file, only an extension"};
    const fs::path parent = video.has_parent_path() ? video.parent_path() : fs::path(".");
    if (auto problem = creatable_folder(parent, "video folder")) return FrameSinkProblem{"video", *problem};
  }
  if (o.window == WindowMode::on && !display_available())
    return FrameSinkProblem{"window", "'on' needs a display, and neither DISPLAY nor WAYLAND_DISPLAY is set; "
                                      "use 'auto' (a window only when there is a display) or 'off'"};
  return std::nullopt;
}

std::optional<FrameSinkProblem> FrameSink::open(const FrameSinkOptions& o) {
  close();
  if (auto problem = check(o)) return problem;
  // Only now are folders made and the codec tried (check() writes nothing).
  if (!o.folder.empty())
    if (auto problem = prepare_folder(o.folder, "frame folder")) return FrameSinkProblem{"folder", *problem};
  if (!o.video.empty()) {
    const fs::path video(o.video);
    if (auto problem = prepare_folder(video.has_parent_path() ? video.parent_path() : fs::path("."), "video folder"))
      return FrameSinkProblem{"video", *problem};
    if (auto problem = probe_video_writer(video, *codec_for(video_extension(o.video)), o.fps)) return FrameSinkProblem{"video", *problem};
  }
  options_ = o;
  frames_ = resized_ = 0;
  last_time_s_.reset();
  video_size_ = {};
  if (!o.folder.empty()) {
    const fs::path index = fs::path(o.folder) / kTimesFile;
    times_.open(index, std::ios::out | std::ios::trunc);
    if (!times_) return FrameSinkProblem{"folder", "cannot create the frame index '" + index.string() + "'"};
    times_ << "# agarre frames: <file name> <time_s>, one frame per line\n" << std::flush;
  }
  const bool want_window = o.window == WindowMode::on || (o.window == WindowMode::automatic && display_available());
  if (want_window) {
    try {
      cv::namedWindow(o.title, cv::WINDOW_AUTOSIZE);
      window_open_ = true;
    } catch (const cv::Exception& e) {
      times_.close();
      return FrameSinkProblem{"window", "cannot open a window on this display (" + std::string(e.what()) +
                                            "); use 'off'"};
    }
  }
  is_open_ = true;
  return std::nullopt;
}

std::string FrameSink::write(const cv::Mat& frame, double time_s) {
  if (!is_open_) return "the frame sink is not open";
  if (frame.empty()) return "the frame is empty";
  if (!supported_frame(frame))
    return "unsupported frame type " + cv::typeToString(frame.type()) + " (valid: CV_8UC1, CV_8UC3, CV_8UC4)";
  if (last_time_s_ && !(time_s > *last_time_s_))
    return "frame time " + std::to_string(time_s) + " s is not after the previous frame's (" +
           std::to_string(*last_time_s_) + " s)";
  if (!options_.folder.empty())
    if (std::string error = write_png(frame, time_s); !error.empty()) return error;
  if (!options_.video.empty())
    if (std::string error = write_video(frame); !error.empty()) return error;
  if (window_open_) {
    try {
      cv::imshow(options_.title, frame);
      cv::waitKey(1);  // lets HighGUI paint the window
    } catch (const cv::Exception& e) {
      return "cannot show the frame in window '" + options_.title + "': " + e.what();
    }
  }
  last_time_s_ = time_s;
  ++frames_;
  return {};
}

std::string FrameSink::write_png(const cv::Mat& frame, double time_s) {
  const std::string name = frame_name(options_.prefix, frames_);
  const fs::path file = fs::path(options_.folder) / name;
  bool written = false;
  std::string error;
  try {
    written = cv::imwrite(file.string(), frame);
  } catch (const cv::Exception& e) {
    error = e.what();
  }
  if (!written) return "cannot write the frame '" + file.string() + "'" + (error.empty() ? "" : ": " + error);
  times_ << name << ' ' << std::fixed << std::setprecision(6) << time_s << '\n' << std::flush;
  if (!times_) return "cannot write the frame index '" + (fs::path(options_.folder) / kTimesFile).string() + "'";
  return {};
}

std::string FrameSink::write_video(const cv::Mat& frame) {
  to_colour(frame, colour_);
  try {
    if (!video_.isOpened()) {
      const auto codec = codec_for(video_extension(options_.video));
      // Written as "<name>.partial.<ext>" and renamed when closed: a video cut by a kill is
      // never taken for a finished one (docs/reliability.md).
      video_.open(partial_video_path(options_.video), codec->fourcc, options_.fps, colour_.size(), true);
      if (!video_.isOpened())
        return "cannot open the video '" + options_.video + "' for " + std::to_string(colour_.cols) + "x" +
               std::to_string(colour_.rows) + " frames with the " + codec->name + " codec";
      video_size_ = colour_.size();
    }
    if (colour_.size() == video_size_) {
      video_.write(colour_);
    } else {
      cv::resize(colour_, resized_frame_, video_size_, 0, 0, cv::INTER_AREA);
      video_.write(resized_frame_);
      ++resized_;
    }
  } catch (const cv::Exception& e) {
    return "cannot write to the video '" + options_.video + "': " + e.what();
  }
  return {};
}

void FrameSink::close() {
  if (video_.isOpened()) {
    video_.release();
    std::error_code ec;
    fs::rename(partial_video_path(options_.video), options_.video, ec);
  }
  if (times_.is_open()) times_.close();
  if (window_open_) {
    try {
      cv::destroyWindow(options_.title);
    } catch (const cv::Exception&) {
      // The window is gone already (closed by the user): nothing left to release.
    }
    window_open_ = false;
  }
  is_open_ = false;
}

std::string FrameSink::summary() const {
  std::ostringstream s;
  s << "wrote " << frames_ << " frame(s)";
  if (frames_ == 0) return s.str();
  const char* separator = ": ";
  if (!options_.folder.empty()) {
    s << separator << "PNG files " << (fs::path(options_.folder) / (options_.prefix + "NNNNNN.png")).string()
      << " indexed in " << (fs::path(options_.folder) / kTimesFile).string();
    separator = "; ";
  }
  if (!options_.video.empty()) {
    s << separator << "video " << options_.video << " (" << video_size_.width << "x" << video_size_.height << " at "
      << options_.fps << " fps";
    if (resized_ > 0) s << ", " << resized_ << " frame(s) of another size resized to fit";
    s << ")";
    separator = "; ";
  }
  if (window_open_) s << separator << "window '" << options_.title << "'";
  return s.str();
}

}  // namespace agarre::vision
