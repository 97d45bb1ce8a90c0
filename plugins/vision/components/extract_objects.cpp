// Object extraction (thesis §4.2.2, §4.2.4, §4.5) as a filter.
//
//            +-------------------+
//   binary ->|  extract_objects  |--> objects
//            +-------------------+
// Every object of the binary image's region of interest: external contour and holes,
// smoothed, m-sampled, clockwise, with the silhouette's moments. An image with no object gives
// a present, empty list (we looked and found nothing); a failure (an image that is object
// everywhere, a wrong format) leaves the output absent.
#include <stdexcept>

#include "agarre/plugin.hpp"
#include "agarre/types/image.hpp"
#include "agarre/vision/object_extractor.hpp"
#include "agarre/vision/port_types.hpp"
#include "agarre/failure_log.hpp"

namespace agarre::vision {
namespace {

class ExtractObjects final : public Component {
 public:
  ExtractObjects() {
    declare_parameter("smoothing_sigma", params_.smoothing_sigma, 1.0,
                      "Gaussian smoothing of each contour (0: the raw pixel chain)")
        .range(0.0, 50.0)
        .units("contour points");
    declare_parameter("m", params_.m, 3, "m-sampling: every m-th contour point is a reference point").range(1, 1000);
    declare_parameter("min_object_area", params_.min_object_area_px, 25.0, "Smaller objects are dropped as noise")
        .range(1.0, 1e9)
        .units("px^2");
    declare_parameter("min_hole_area", params_.min_hole_area_px, 9.0,
                      "Smaller holes are filled (part of the silhouette)")
        .range(1.0, 1e9)
        .units("px^2");
  }

  Status configure() override {
    try {
      extractor_ = std::make_unique<ObjectExtractor>(params_);
    } catch (const std::invalid_argument& e) {
      return Status::refuse(e.what());
    }
    return Status::success();
  }

  void step(const StepContext&) override {
    const Image* in = binary_.get();
    if (!in) return;
    ObjectList& out = objects_.write_at(binary_.stamp().time_s);
    const ExtractionResult result = extractor_->extract(in->pixels, in->region(), out);
    if (result.ok || result.status == ExtractionStatus::no_object) {
      failures_.succeeded();
      return;
    }
    objects_.clear();
    failures_.failed("no objects: " + result.reason);
  }

 private:
  Input<Image>& binary_ = declare_input<Image>("binary", "CV_8UC1 binary image, non-zero on objects");
  Output<ObjectList>& objects_ = declare_output<ObjectList>(
      "objects", "Every object of the region, in raster order; empty when there is none, absent on failure");
  ExtractionParams params_;
  std::unique_ptr<ObjectExtractor> extractor_;
  FailureLog failures_{*this};
};

}  // namespace
}  // namespace agarre::vision

AGARRE_COMPONENT(agarre::vision::ExtractObjects, "vision.extract_objects",
                 "Contours of every object with its holes, smoothed, m-sampled and clockwise, and its moments (thesis §4.2.2, §4.5).")
