#include "agarre/vision/object_selection.hpp"

namespace agarre::vision {

cv::Point2d image_centre(cv::Size size) { return {0.5 * (size.width - 1), 0.5 * (size.height - 1)}; }

std::optional<std::size_t> select_object(const ObjectList& objects, const SelectionParams& params,
                                         std::optional<cv::Point2d> reference) {
  const cv::Point2d point = reference.value_or(image_centre(objects.image_size));
  const auto score = [&](const ObjectDescription& object) {  // the selected object has the highest
    const cv::Point2d d = object.moments.centroid - point;
    switch (params.criterion) {
      case SelectionCriterion::largest: return object.moments.area_px2;
      case SelectionCriterion::smallest: return -object.moments.area_px2;
      case SelectionCriterion::closest: return -d.dot(d);
      case SelectionCriterion::farthest: return d.dot(d);
    }
    return 0.0;
  };
  std::optional<std::size_t> best;
  double best_score = 0.0;
  for (std::size_t i = 0; i < objects.objects.size(); ++i) {
    const ObjectDescription& object = objects.objects[i];
    if (params.exclude_touching_border && object.touches_border) continue;
    const double s = score(object);
    if (!best || s > best_score) {
      best = i;
      best_score = s;
    }
  }
  return best;
}

}  // namespace agarre::vision
