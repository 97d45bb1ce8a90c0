// A sensor that shows one image file every cycle: try a pipeline on a photograph, or time it
// without the cost of decoding a file per cycle (benchmarks).
//
//          +---------------+
//   roi -->|  still_image  |--> image
//          +---------------+
// The file is decoded once, in configure(); every cycle's image shares that buffer (no copy,
// no allocation), which is safe because consumers never write into their inputs.
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "active_window.hpp"
#include "agarre/plugin.hpp"
#include "agarre/vision/read_image.hpp"
#include "agarre/types/image.hpp"

namespace agarre::vision {
namespace {

class StillImage final : public Component {
 public:
  StillImage() {
    declare_parameter("file", file_, std::string(), "Image file to show (PNG, JPEG, BMP, TIFF, PGM)");
    declare_parameter("grey", grey_, true, "Decode as an 8-bit grey image (else 8-bit BGR colour)");
    declare_parameter("camera", camera_, std::string("left"), "Camera name stamped on the images");
  }

  Status configure() override {
    if (file_.empty()) return Status::refuse("parameter 'file' is empty: give the image file to show");
    auto read = vision::read_image(file_, grey_ ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
    if (!read.error.empty()) return Status::refuse("parameter 'file': " + read.error);
    pixels_ = read.pixels;
    return Status::success();
  }

  void step(const StepContext&) override {
    Image& out = image_.write();
    out.pixels = pixels_;
    out.camera = camera_;
    out.roi = requested_window(roi_, pixels_.size());
  }

 private:
  Input<cv::Rect>& roi_ = declare_input<cv::Rect>(
      "roi", "Region of interest to stamp on the image (active sensing; connect with delay=\"1\")", Presence::optional);
  Output<Image>& image_ = declare_output<Image>("image", "The image, every cycle");
  std::string file_;
  bool grey_;
  std::string camera_;
  cv::Mat pixels_;
};

}  // namespace
}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::StillImage, "vision.still_image", "Shows one image file every cycle, decoded once.")
