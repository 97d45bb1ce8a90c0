// vision.side_by_side: the global viewer's composition of thesis §6.6 (figure 3.5): the two
// views of the stereo pair, usually already annotated, in one image, left then right.
//
//            +-----------------------+
//   left --->|                       |
//   right -->|  vision.side_by_side  |--> image   agarre.Image
//            +-----------------------+
//   right is optional: without it (unconnected or absent this cycle) the left view passes alone.
#include <array>

#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/side_by_side.hpp"

namespace agarre::vision {

class SideBySide final : public Component {
 public:
  SideBySide() {
    declare_parameter("gap_px", gap_px_, 8, "Width of the grey band between the views").range(0, 1024).units("px");
  }

  void step(const StepContext&) override {
    const Image* left = left_.get();
    if (left == nullptr) return;  // no left view: nothing to compose, the output stays absent
    const Image* right = right_.get();
    Image& out = out_.write_at(left_.stamp().time_s);
    const std::array<cv::Mat, 2> views{left->pixels, right != nullptr ? right->pixels : cv::Mat()};
    side_by_side(views, gap_px_, out.pixels);  // throws for an unsupported type: reported by the executor
    out.camera = right != nullptr ? left->camera + "+" + right->camera : left->camera;
    out.roi = {};  // the views' windows do not make one window of the composite
  }

 private:
  Input<Image>& left_ = declare_input<Image>("left", "Left view: 8-bit grey, BGR or BGRA");
  Input<Image>& right_ = declare_input<Image>("right", "Right view, placed after the left one", Presence::optional);
  Output<Image>& out_ = declare_output<Image>(
      "image", "The views side by side, top-aligned; grey when both are grey, BGR otherwise; camera 'left+right'");
  int gap_px_ = 8;
};

}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::SideBySide, "vision.side_by_side",
                 "Composes the left and right views side by side (the stereo global viewer).")
