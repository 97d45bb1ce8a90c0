// Object selection (thesis §4.2.3) as a filter, and the source of the active-sensing window
// (thesis §7.3): the selected object's bounding box, grown by a margin, fed back one cycle
// late to the image sensor's region-of-interest input.
//
//               +-----------------+
//   objects   ->|                 |--> object, centroid, roi
//   reference ->|  select_object  |
//               +-----------------+
// `reference` (optional) is the point the closest/farthest criteria measure from; unconnected
// or absent, default_reference_px, or the image centre (as in the thesis). Feeding back `centroid` through a delayed
// connection follows the object seen last cycle.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/object_selection.hpp"
#include "agarre/vision/port_types.hpp"

namespace agarre::vision {
namespace {

SelectionCriterion parse_criterion(const std::string& text) {
  if (text == "smallest") return SelectionCriterion::smallest;
  if (text == "closest") return SelectionCriterion::closest;
  if (text == "farthest") return SelectionCriterion::farthest;
  return SelectionCriterion::largest;
}

// The window around an object for the next cycle: its bounding box grown by `margin` pixels
// on every side and by `growth` times its size (the object moves between cycles), clipped
// to the image.
cv::Rect window_around(const ObjectDescription& object, cv::Size image, int margin, double growth) {
  const cv::Rect box = object.bounding_box;
  const int grow_u = margin + static_cast<int>(growth * box.width);
  const int grow_v = margin + static_cast<int>(growth * box.height);
  const cv::Rect grown(box.x - grow_u, box.y - grow_v, box.width + 2 * grow_u, box.height + 2 * grow_v);
  return grown & cv::Rect(0, 0, image.width, image.height);
}

class SelectObject final : public Component {
 public:
  SelectObject() {
    declare_parameter("criterion", criterion_, std::string("largest"),
                      "largest or smallest silhouette area; closest to or farthest from the reference point")
        .one_of({"largest", "smallest", "closest", "farthest"});
    declare_parameter("exclude_touching_border", params_.exclude_touching_border, false,
                      "Leave out objects cut by the border of the image or of the searched window");
    declare_parameter("roi_margin", roi_margin_, 16, "Pixels added on every side of the bounding box for the window")
        .range(0, 10000)
        .units("px");
    declare_parameter("roi_growth", roi_growth_, 0.25,
                      "Fraction of the bounding box's size added on every side (room for the object to move)")
        .range(0.0, 10.0);
    declare_parameter("default_reference_px", default_reference_, std::vector<double>{},
                      "[u v]: the point the closest/farthest criteria measure from while the reference input has no "
                      "value (e.g. where the table under the gripper appears); empty: the image centre")
        .units("px");
  }

  Status configure() override {
    params_.criterion = parse_criterion(criterion_);
    if (!default_reference_.empty() && default_reference_.size() != 2)
      return Status::refuse("parameter 'default_reference_px' needs two numbers [u v], got " +
                            std::to_string(default_reference_.size()));
    default_point_.reset();
    if (default_reference_.size() == 2) default_point_ = cv::Point2d(default_reference_[0], default_reference_[1]);
    return Status::success();
  }

  void step(const StepContext& ctx) override {
    const ObjectList* list = objects_.get();
    if (!list) return;  // nothing was looked at: no news, not a loss
    const cv::Point2d* reference = reference_.get();
    const auto index = select_object(*list, params_, reference ? std::optional(*reference) : default_point_);
    if (!index) {
      if (seen_) ctx.raise(signal::lost, "no object qualifies in the region searched");
      seen_ = false;
      return;
    }
    seen_ = true;
    const double time_s = objects_.stamp().time_s;
    const ObjectDescription& chosen = list->objects[*index];
    object_.write_at(time_s) = chosen;  // copy-assigns into the slot's buffers
    centroid_.write_at(time_s) = chosen.moments.centroid;
    roi_.write_at(time_s) = window_around(chosen, list->image_size, roi_margin_, roi_growth_);
  }

 private:
  Input<ObjectList>& objects_ = declare_input<ObjectList>("objects", "Objects found in one image");
  Input<cv::Point2d>& reference_ = declare_input<cv::Point2d>(
      "reference", "Point the closest/farthest criteria measure from (default: the image centre)", Presence::optional);
  Output<ObjectDescription>& object_ = declare_output<ObjectDescription>("object", "The selected object; absent when none qualifies");
  Output<cv::Point2d>& centroid_ = declare_output<cv::Point2d>("centroid", "Centroid of the selected object's silhouette");
  Output<cv::Rect>& roi_ = declare_output<cv::Rect>(
      "roi", "Window around the selected object for the next cycle (connect with delay=\"1\" to a sensor's roi)");
  std::string criterion_;
  SelectionParams params_;
  std::vector<double> default_reference_;
  std::optional<cv::Point2d> default_point_;  // default_reference_px as a point, set at configure
  int roi_margin_;
  double roi_growth_;
  bool seen_ = false;  // an object was selected last time a list came: `lost` is raised once per loss
};

}  // namespace
}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::SelectObject, "vision.select_object",
                 "Selects one object by size or distance to a point (thesis §4.2.3), and the window around it for active sensing.")
