// Image components for the image-chain demo and benchmarks. Each writes into its output's
// own buffer with a size-preserving operation, so steady-state cycles allocate nothing.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"

namespace agarre::demo {

//            +----------------+
//            |  image_source  |--> image
//            +----------------+
// A grey image with a bright disk moving on a circle: a stand-in camera.
class ImageSource final : public Component {
 public:
  ImageSource() {
    declare_parameter("width", width_, 640, "Image width").range(8, 8192).units("px");
    declare_parameter("height", height_, 480, "Image height").range(8, 8192).units("px");
    declare_parameter("radius", radius_, 40.0, "Disk radius").range(1.0, 4096.0).units("px");
    declare_parameter("speed", speed_, 1.0, "Angular speed of the disk").units("rad/s");
    declare_parameter("camera", camera_, std::string("left"), "Camera name stamped on the images");
  }
  void step(const StepContext& ctx) override {
    Image& img = image_.write();
    img.camera = camera_;
    img.pixels.create(height_, width_, CV_8UC1);  // no-op after the first cycle
    img.pixels = cv::Scalar(40);  // not setTo(): it allocates a scratch buffer on every call
    const double a = speed_ * ctx.time_s();
    const cv::Point c(static_cast<int>(width_ / 2 + width_ / 4 * std::cos(a)), static_cast<int>(height_ / 2 + height_ / 4 * std::sin(a)));
    cv::circle(img.pixels, c, static_cast<int>(radius_), cv::Scalar(220), cv::FILLED);
  }

 private:
  Output<Image>& image_ = declare_output<Image>("image", "Synthetic grey image");
  int width_, height_;
  double radius_, speed_;
  std::string camera_;
};

//           +----------+
//   image ->|  invert  |--> image
//           +----------+
class Invert final : public Component {
 public:
  void step(const StepContext&) override {
    const Image* in = in_.get();
    if (!in) return;
    Image& out = out_.write();
    cv::bitwise_not(in->pixels, out.pixels);
    out.camera = in->camera;
  }

 private:
  Input<Image>& in_ = declare_input<Image>("image", "Input image");
  Output<Image>& out_ = declare_output<Image>("image", "255 - input");
};

//           +---------+
//   image ->|  scale  |--> image
//           +---------+
class Scale final : public Component {
 public:
  Scale() {
    declare_parameter("gain", gain_, 1.0, "Multiplier").range(0.0, 255.0);
    declare_parameter("offset", offset_, 0.0, "Added after the multiplier").range(-255.0, 255.0);
  }
  void step(const StepContext&) override {
    const Image* in = in_.get();
    if (!in) return;
    Image& out = out_.write();
    in->pixels.convertTo(out.pixels, -1, gain_, offset_);  // saturating, same type
    out.camera = in->camera;
  }

 private:
  Input<Image>& in_ = declare_input<Image>("image", "Input image");
  Output<Image>& out_ = declare_output<Image>("image", "gain * input + offset, saturated");
  double gain_, offset_;
};

//           +--------------+
//   image ->|  mean_level  |--> mean
//           +--------------+
class MeanLevel final : public Component {
 public:
  void step(const StepContext&) override {
    if (const Image* in = in_.get()) mean_.set(cv::mean(in->pixels)[0]);
  }

 private:
  Input<Image>& in_ = declare_input<Image>("image", "Input image");
  Output<double>& mean_ = declare_output<double>("mean", "Mean grey level of the first channel");
};

}  // namespace agarre::demo

AGARRE_COMPONENT(agarre::demo::ImageSource, "demo.image_source", "Synthetic camera: a disk moving on a grey background.")
AGARRE_COMPONENT(agarre::demo::Invert, "demo.invert", "Inverts an 8-bit image into its own buffer.")
AGARRE_COMPONENT(agarre::demo::Scale, "demo.scale", "Scales and offsets an image into its own buffer.")
AGARRE_COMPONENT(agarre::demo::MeanLevel, "demo.mean_level", "Mean grey level of an image.")
