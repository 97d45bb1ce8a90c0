// vision.stereo_sequence: plays a stereo pair of image sequences from disk (folders or list files
// with time stamps), one pair per cycle, stamped with the frames' own times. With an empty
// `right` it plays a mono sequence on `left` only. Active sensing (thesis §7.3): a window given
// on roi_left / roi_right (through a delayed connection) is stamped on the image as its roi.
//
//                 +---------------------------+
//   roi_left  --->|  vision.stereo_sequence   |--> left   agarre.Image
//   roi_right --->|                           |--> right  agarre.Image
//                 +---------------------------+
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>

#include "active_window.hpp"
#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/read_image.hpp"
#include "image_sequence.hpp"

namespace agarre::vision {

class StereoSequence final : public Component {
 public:
  StereoSequence() {
    declare_parameter("left", left_path_, std::string(),
                      "Left images: a folder (its times.txt if present, else its image files in name order) or a "
                      "list file of '<file name> [time_s]' lines");
    declare_parameter("right", right_path_, std::string(),
                      "Right images, as 'left'; empty for a mono sequence (only 'left' is written)");
    declare_parameter("rate_hz", rate_hz_, 10.0, "Frame rate that stamps sequences without times (frame k at k / rate_hz)")
        .range(0.001, 10000.0)
        .units("Hz");
    declare_parameter("loop", loop_, false, "Start again at the first pair after the last one");
    declare_parameter("done_at_end", done_at_end_, true, "Raise 'done' in the cycle that plays the last pair (without loop)");
    declare_parameter("grey", grey_, true, "Decode as grey (CV_8UC1); false keeps colour (CV_8UC3, BGR)");
    declare_parameter("camera_left", camera_left_, std::string("left"), "Camera name stamped on the left images");
    declare_parameter("camera_right", camera_right_, std::string("right"), "Camera name stamped on the right images");
  }

  Status configure() override {
    if (left_path_.empty()) return Status::refuse("parameter 'left' is empty: name a folder of images or a list file");
    ImageSequenceRead left = read_image_sequence(left_path_);
    if (!left.sequence) return Status::refuse("parameter 'left': " + left.error);
    left_ = std::move(*left.sequence);
    right_.reset();
    if (!right_path_.empty()) {
      ImageSequenceRead right = read_image_sequence(right_path_);
      if (!right.sequence) return Status::refuse("parameter 'right': " + right.error);
      right_ = std::move(*right.sequence);
      if (right_->frames.size() != left_.frames.size())
        return Status::refuse("'left' has " + std::to_string(left_.frames.size()) + " frame(s) (" + left_.source +
                              ") but 'right' has " + std::to_string(right_->frames.size()) + " (" + right_->source +
                              "): a stereo sequence needs one right image per left image");
    }
    // The first pair, decoded now, fixes the size every later frame must have.
    cv::Mat first_left, first_right;
    image_size_ = cv::Size();  // not yet known: the library's limit applies to the first frame
    if (!decode(left_.frames.front().file, first_left)) return Status::refuse("parameter 'left': " + last_decode_error_);
    if (right_) {
      if (!decode(right_->frames.front().file, first_right)) return Status::refuse("parameter 'right': " + last_decode_error_);
      if (first_right.size() != first_left.size())
        return Status::refuse("left and right images differ in size: '" + left_.frames.front().file.string() + "' is " +
                              size_text(first_left.size()) + ", '" + right_->frames.front().file.string() + "' is " +
                              size_text(first_right.size()));
    }
    image_size_ = first_left.size();
    return Status::success();
  }

  Status start() override {
    next_ = 0;
    time_offset_s_ = 0.0;
    ended_ = false;
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    if (ended_ || left_.frames.empty()) return;
    if (next_ == left_.frames.size()) {  // only reached when looping
      time_offset_s_ += sequence_period_s();
      next_ = 0;
    }
    const std::size_t k = next_++;
    play(left_, k, decoded_left_, left_out_, camera_left_, roi_left_);
    if (right_) play(*right_, k, decoded_right_, right_out_, camera_right_, roi_right_);
    if (next_ == left_.frames.size() && !loop_) {
      ended_ = true;
      if (done_at_end_)
        ctx.raise(signal::done, "end of the sequence '" + left_.source + "' (" + std::to_string(left_.frames.size()) +
                                    " frame(s))");
    }
  }

 private:
  static std::string size_text(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

  // Reads the file into a reused buffer and decodes it into `image`. Decoding allocates: with a
  // destination matrix, cv::imdecode leaves it untouched when the data is not an image, so a
  // failure could not be told from success.
  bool decode(const std::filesystem::path& file, cv::Mat& image) {
    last_decode_error_ = "cannot read '" + file.string() + "'";
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    in.seekg(0, std::ios::end);
    const std::streamoff length = in.tellg();
    if (length <= 0) return false;
    in.seekg(0);
    file_bytes_.resize(static_cast<std::size_t>(length));
    if (!in.read(reinterpret_cast<char*>(file_bytes_.data()), length)) return false;
    // After the first pair every frame must have its size: a header declaring more is refused
    // before decoding, as any image past the library's limit.
    const std::uint64_t limit = image_size_.area() > 0 ? static_cast<std::uint64_t>(image_size_.area()) : vision::kMaxImagePixels;
    auto decoded = vision::decode_image(file_bytes_, file.string(), grey_ ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR, limit);
    if (!decoded.error.empty()) {
      last_decode_error_ = decoded.error;
      return false;
    }
    image = decoded.pixels;
    return true;
  }

  double frame_time_s(const ImageSequence& seq, std::size_t k) const {
    const auto& t = seq.frames[k].time_s;
    return time_offset_s_ + (t ? *t : static_cast<double>(k) / rate_hz_);
  }
  // How much later the second play of a looped sequence starts: its span plus one frame interval.
  double sequence_period_s() const {
    const std::size_t n = left_.frames.size();
    if (!left_.has_times()) return static_cast<double>(n) / rate_hz_;
    const double first = *left_.frames.front().time_s, last = *left_.frames.back().time_s;
    return n > 1 ? (last - first) * static_cast<double>(n) / static_cast<double>(n - 1) : 1.0 / rate_hz_;
  }

  // Frame k of `seq` on `out`; absent, with an error logged, when its file does not decode to an
  // image of the sequence's size.
  void play(const ImageSequence& seq, std::size_t k, cv::Mat& pixels, Output<Image>& out, const std::string& camera,
            const Input<cv::Rect>& roi) {
    const std::filesystem::path& file = seq.frames[k].file;
    if (!decode(file, pixels)) {
      log(LogLevel::error, last_decode_error_ + ": its frame is skipped");
      return;
    }
    if (pixels.size() != image_size_) {
      log(LogLevel::error, "'" + file.string() + "' is " + size_text(pixels.size()) + ", the sequence is " +
                               size_text(image_size_) + ": its frame is skipped");
      return;
    }
    Image& image = out.write_at(frame_time_s(seq, k));
    pixels.copyTo(image.pixels);  // into the slot's own buffer: no allocation once sized
    image.camera = camera;
    image.roi = requested_window(roi, image_size_);
  }

  Input<cv::Rect>& roi_left_ = declare_input<cv::Rect>(
      "roi_left", "Window of the left image to process (from last cycle's object, delayed); absent: whole image",
      Presence::optional);
  Input<cv::Rect>& roi_right_ =
      declare_input<cv::Rect>("roi_right", "Window of the right image to process, as roi_left", Presence::optional);
  Output<Image>& left_out_ =
      declare_output<Image>("left", "Left image, stamped with its frame time, roi = the requested window clipped");
  Output<Image>& right_out_ =
      declare_output<Image>("right", "Right image, as left; never written for a mono sequence");

  std::string left_path_, right_path_, camera_left_, camera_right_;
  double rate_hz_;
  bool loop_, done_at_end_, grey_;

  ImageSequence left_;
  std::optional<ImageSequence> right_;
  cv::Size image_size_;
  std::size_t next_ = 0;
  double time_offset_s_ = 0.0;
  bool ended_ = false;
  std::vector<uchar> file_bytes_;
  std::string last_decode_error_;  // why the last decode() failed, naming the file
  cv::Mat decoded_left_, decoded_right_;  // the frames just decoded
};

}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::StereoSequence, "vision.stereo_sequence",
                 "Plays left/right image sequences from folders or time-stamped list files.")
