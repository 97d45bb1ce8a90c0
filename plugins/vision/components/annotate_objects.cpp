// vision.annotate_objects: the objects viewer of thesis §6.6, as one layer of an annotation
// chain. It draws the objects found in an image (contours, holes, reference points), the
// selected object (highlight, centroid, inertia axes, bounding box), the region of interest
// and a caption onto a colour copy of the image. Later packages chain their own annotators
// (grasps, targets) after it, image to image.
//
//              +----------------------------+
//   image ---->|                            |
//   objects -->|  vision.annotate_objects   |--> image   agarre.Image, BGR
//   object --->|                            |
//              +----------------------------+
//   objects and object are optional.
#include <cstdio>
#include <string>
#include <vector>

#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/drawing.hpp"
#include "agarre/vision/port_types.hpp"

namespace agarre::vision {

class AnnotateObjects final : public Component {
 public:
  AnnotateObjects() {
    declare_parameter("reference_points", style_.draw_reference_points, true,
                      "Draw the m-sampled reference points of every contour as dots");
    declare_parameter("axes", style_.draw_axes, true,
                      "Draw the selected object's minimum- and maximum-inertia axes through its centroid");
    declare_parameter("bounding_box", style_.draw_bounding_box, true, "Draw the selected object's bounding box");
    declare_parameter("roi", draw_roi_, true, "Draw the image's region of interest when it has one");
    declare_parameter("caption", draw_caption_, true,
                      "Write camera, cycle, time and object counts at the top-left corner");
    declare_parameter("thickness_px", thickness_px_, 1,
                      "Line thickness of contours and boxes; the selected object is drawn one pixel thicker")
        .range(1, 16)
        .units("px");
  }

  Status configure() override {
    style_.line_thickness_px = thickness_px_;
    style_.selected_thickness_px = thickness_px_ + 1;
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const Image* in = image_.get();
    if (in == nullptr) return;  // nothing to draw on: the output stays absent
    Image& out = out_.write_at(image_.stamp().time_s);  // keep the camera's acquisition time
    to_colour(in->pixels, out.pixels);  // throws for an unsupported type: reported by the executor
    out.camera = in->camera;
    out.roi = in->roi;

    const ObjectList* objects = objects_.get();
    const ObjectDescription* selected = object_.get();
    if (draw_roi_ && !in->roi.empty()) draw_region_of_interest(out.pixels, in->region(), style_);
    if (objects != nullptr) draw_objects(out.pixels, *objects, style_);
    if (selected != nullptr) draw_selected_object(out.pixels, *selected, style_);
    if (draw_caption_) {
      caption(ctx, *in, objects, selected);
      draw_caption(out.pixels, lines_, style_);
    }
  }

 private:
  void caption(const StepContext& ctx, const Image& in, const ObjectList* objects, const ObjectDescription* selected) {
    lines_.resize(1);
    char text[160];
    std::snprintf(text, sizeof text, "%s  cycle %llu  t=%.3f s", in.camera.empty() ? "(no camera name)" : in.camera.c_str(),
                  static_cast<unsigned long long>(ctx.cycle()), ctx.time_s());
    lines_[0] = text;
    if (objects_.connected()) {
      if (objects == nullptr) {
        lines_.emplace_back("objects: none this cycle");
      } else {
        int cut = 0;
        for (const ObjectDescription& o : objects->objects) cut += o.touches_border ? 1 : 0;
        std::snprintf(text, sizeof text, "objects: %zu (%d cut by the border)", objects->objects.size(), cut);
        lines_.emplace_back(text);
      }
    }
    if (object_.connected()) {
      if (selected == nullptr) {
        lines_.emplace_back("selected: none");
      } else {
        std::snprintf(text, sizeof text, "selected: %.0f px^2 at (%.1f, %.1f)", selected->moments.area_px2,
                      selected->moments.centroid.x, selected->moments.centroid.y);
        lines_.emplace_back(text);
      }
    }
  }

  Input<Image>& image_ = declare_input<Image>("image", "Image to draw on: 8-bit grey, BGR or BGRA");
  Input<ObjectList>& objects_ = declare_input<ObjectList>(
      "objects", "Objects found in this image, in its full-image pixels", Presence::optional);
  Input<ObjectDescription>& object_ = declare_input<ObjectDescription>(
      "object", "The selected object, highlighted", Presence::optional);
  Output<Image>& out_ = declare_output<Image>(
      "image", "BGR copy of the image with the annotations; same camera name, region of interest and time stamp");

  DrawingStyle style_;
  bool draw_roi_ = true;
  bool draw_caption_ = true;
  int thickness_px_ = 1;
  std::vector<std::string> lines_;  // the caption, reused between cycles
};

}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::AnnotateObjects, "vision.annotate_objects",
                 "Draws objects, holes, reference points, the selected object with its axes, the region of interest and a caption on an image.")
