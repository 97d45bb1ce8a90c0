// grasp.annotate: the grasp viewer of thesis §6.6, as one layer of an annotation chain, drawn
// like figures 5.7 and 5.10: grasp regions along the contours, candidate grasps as thin
// double arrows (squeezing and expansion in two colours), the selected grasp thick, a caption
// with its evaluation and a legend.
//
//                 +------------------+
//   image ------->|                  |
//   candidates -->|  grasp.annotate  |--> image   agarre.Image, BGR
//   grasp ------->|                  |
//   status ------>|                  |
//                 +------------------+
//   candidates, grasp and status are optional.
#include <string>
#include <vector>

#include "agarre/grasp/grasp_drawing.hpp"
#include "agarre/grasp/port_types.hpp"
#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/drawing.hpp"

namespace agarre::grasp {
namespace {

class AnnotateGrasps final : public Component {
 public:
  AnnotateGrasps() {
    declare_parameter("regions", draw_regions_, true, "Draw the grasp regions as coloured runs along the contours");
    declare_parameter("max_candidates", max_candidates_, 30,
                      "Candidate grasps drawn as thin arrows, best first (-1: all, 0: none)")
        .range(-1, 100000);
    declare_parameter("caption", draw_caption_, true,
                      "Write the search's outcome and the selected grasp's criteria at the top-left corner");
    declare_parameter("legend", draw_legend_, true, "Explain the colours at the bottom-left corner");
    declare_parameter("thickness_px", style_.selected_thickness_px, 3, "Line thickness of the selected grasp's arrow")
        .range(1, 16)
        .units("px");
  }

  void step(const StepContext&) override {
    const Image* in = image_.get();
    if (in == nullptr) return;  // nothing to draw on: the output stays absent
    Image& out = out_.write_at(image_.stamp().time_s);  // keep the camera's acquisition time
    vision::to_colour(in->pixels, out.pixels);  // throws for an unsupported type: reported by the executor
    out.camera = in->camera;
    out.roi = in->roi;

    const GraspCandidates* candidates = candidates_.get();
    const SelectedGrasp* grasp = grasp_.get();
    if (candidates != nullptr) {
      if (draw_regions_) draw_grasp_regions(out.pixels, *candidates, style_);
      draw_candidate_grasps(out.pixels, *candidates, max_candidates_, style_);
    }
    if (grasp != nullptr) draw_selected_grasp(out.pixels, *grasp, style_);
    if (draw_caption_) {
      lines_.clear();
      if (candidates_.connected() && candidates == nullptr) lines_.emplace_back("grasp search: no object this cycle");
      if (const std::string* status = status_.get()) lines_.push_back(status_line(*status));
      grasp_caption(candidates, grasp, lines_);
      vision::draw_caption(out.pixels, lines_);
    }
    if (draw_legend_) draw_grasp_legend(out.pixels, style_);
  }

 private:
  Input<Image>& image_ = declare_input<Image>("image", "Image to draw on: 8-bit grey, BGR or BGRA");
  Input<GraspCandidates>& candidates_ = declare_input<GraspCandidates>(
      "candidates", "Every candidate grasp and the grasp regions, full-image pixels", Presence::optional);
  Input<SelectedGrasp>& grasp_ = declare_input<SelectedGrasp>("grasp", "The selected grasp, highlighted", Presence::optional);
  Output<Image>& out_ = declare_output<Image>(
      "image", "BGR copy of the image with the grasp layer; same camera name, region of interest and time stamp");

  Input<std::string>& status_ = declare_input<std::string>(
      "status", "A status to write first in the caption, \"<word>: <sentence>\" (e.g. tracking.grasp_tracker's)",
      Presence::optional);

  // "<word>: <sentence>" -> "status: <word>: <sentence>", shortened to fit a 640 px caption.
  static std::string status_line(const std::string& status) {
    constexpr std::size_t max_length = 70;
    std::string line = "status: ";
    line += status;
    if (line.size() > max_length) {
      line.resize(max_length - 3);
      line += "...";
    }
    return line;
  }

  GraspDrawingStyle style_;
  bool draw_regions_ = true;
  bool draw_caption_ = true;
  bool draw_legend_ = true;
  int max_candidates_ = 30;
  std::vector<std::string> lines_;  // the caption, reused between cycles
};

}  // namespace
}  // namespace agarre::grasp

AGARRE_COMPONENT(agarre::grasp::AnnotateGrasps, "grasp.annotate",
                 "Draws grasp regions, candidate grasps (squeezing, expansion) and the selected grasp with its "
                 "evaluation on an image (thesis figures 5.7, 5.10).")
